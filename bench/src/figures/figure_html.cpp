#include "figure_html.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "interactive_charts.hpp"

namespace swimbench::bench {

namespace fs = std::filesystem;

std::string base64(const std::string& in) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(in[i]) << 16) |
                       (static_cast<unsigned char>(in[i + 1]) << 8) |
                       static_cast<unsigned char>(in[i + 2]);
    for (int s : {18, 12, 6, 0}) out += k[(v >> s) & 63];
  }
  if (i < in.size()) {
    unsigned v = static_cast<unsigned char>(in[i]) << 16;
    if (i + 1 < in.size()) v |= static_cast<unsigned char>(in[i + 1]) << 8;
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += i + 1 < in.size() ? k[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string read_all(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<')
      o += "&lt;";
    else if (c == '>')
      o += "&gt;";
    else if (c == '&')
      o += "&amp;";
    else
      o += c;
  }
  return o;
}

std::string figure_html(const fs::path& dir, const std::string& png, const std::string& caption,
                        const std::string& link_prefix) {
  const std::string data = fs::path(png).replace_extension(".json").string();
  const nlohmann::json spec =
      chart_spec(nlohmann::json::parse(read_all(dir / data), nullptr, false));
  const std::string image = "<img alt=\"" + escape(png) + "\" src=\"data:image/png;base64," +
                            base64(read_all(dir / png)) + "\">";
  std::string h = "<figure>";
  if (spec.is_null())
    h += image;
  else
    h += chart_element("chart-" + fs::path(png).stem().string(), spec) +
         "<details><summary>the same as a still image</summary>" + image + "</details>";
  const std::string link = link_prefix + data;
  return h + "<figcaption>" + escape(caption) + " <a href=\"" + escape(link) +
         "\">(the numbers, JSON)</a></figcaption></figure>\n";
}

void write_text_file(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  std::ofstream f(tmp);
  f << text;
  f.close();
  if (!f) throw std::runtime_error("cannot write " + tmp.string());
  fs::rename(tmp, path);
}

std::string page_head(const std::string& title) {
  return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" +
         escape(title) +
         "</title><style>body{font-family:sans-serif;margin:2em;color:#222;max-width:1100px}"
         "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:3px "
         "8px;text-align:right}th{background:#eee}td.l{text-align:left}tr.invalid{color:#b00}"
         "figure{margin:1.5em 0}figcaption{font-size:90%;color:#555}</style>\n" +
         chart_library_scripts() + "</head><body>\n";
}

}  // namespace swimbench::bench
