#pragma once
// A figure on an HTML page (the report's, reproduce's): its interactive chart when its data file
// has one, the PNG embedded (folded below the chart), the caption and a link to the numbers.
#include <filesystem>
#include <string>

namespace swimbench::bench {

std::string base64(const std::string& in);
std::string read_all(const std::filesystem::path& p);  // "" when it cannot be read
std::string escape(const std::string& s);              // for HTML text: <, >, &

// `png` in `dir`, its data beside it (same name, .json); the page links to the data as
// `link_prefix` + its name (the page's path to dir).
std::string figure_html(const std::filesystem::path& dir, const std::string& png,
                        const std::string& caption, const std::string& link_prefix);
// Written beside, then renamed over: a reader never sees half a page. Throws
// std::runtime_error naming the file.
void write_text_file(const std::filesystem::path& path, const std::string& text);
// The page's <head>: its title, the style of the report, the charting library inline.
std::string page_head(const std::string& title);

}  // namespace swimbench::bench
