// A fresh directory under /tmp for one test, removed with everything in it when the test ends.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <stdexcept>
#include <string>

namespace swimbench::bench {

struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& what = "test") {
    std::string tmpl = "/tmp/swimbench-" + what + "-XXXXXX";
    if (!::mkdtemp(tmpl.data())) throw std::runtime_error("cannot make a directory under /tmp");
    path = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

}  // namespace swimbench::bench
