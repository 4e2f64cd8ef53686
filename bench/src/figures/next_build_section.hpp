#pragma once
// The report's section "For the next build": what `swimbench design` proposed from this
// experiment (DIR/next-build/design.json), its figures against the built robot's, and a drawing
// of both robots' actuators along the body.
#include <filesystem>
#include <string>

namespace swimbench::bench {

// The section's HTML, or an empty string when the experiment has no design yet; a design file
// that does not read gives a line saying so instead of the section.
std::string next_build_section(const std::filesystem::path& experiment_dir);

}  // namespace swimbench::bench
