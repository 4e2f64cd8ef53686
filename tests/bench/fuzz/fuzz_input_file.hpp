#pragma once
// The readers under test take a path, as the commands do: each input is written to a file of
// its own name in a directory of this process (in /dev/shm when there is one: no disk traffic),
// beside empty files of the names a configuration may refer to, so that the reader goes past
// its "file exists" checks.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace swimbench::fuzz {

inline const std::filesystem::path& input_dir() {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path base =
        std::filesystem::is_directory("/dev/shm") ? "/dev/shm" : "/tmp";
    auto d = base / ("swimbench-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    for (const char* name : {"plant.yaml", "gait.json", "actuate.yaml", "calibration.yaml"})
      std::ofstream(d / name);
    return d;
  }();
  return dir;
}

// Writes the input as `name` in the input directory; returns its path.
inline std::string write_input(const std::uint8_t* data, std::size_t size,
                               const std::string& name) {
  const auto path = input_dir() / name;
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path.string();
}

// A named error names the file it is about (every reader's errors begin with the path).
inline bool names_the_file(const std::exception& e, const std::string& path) {
  return std::string(e.what()).rfind(path, 0) == 0;
}

}  // namespace swimbench::fuzz
