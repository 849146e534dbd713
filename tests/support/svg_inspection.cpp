#include "support/svg_inspection.h"

#include <sstream>

namespace partfeed::test {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

std::string tag_problem(const std::string& xml) {
  std::vector<std::string> open;
  for (std::size_t at = xml.find('<'); at != std::string::npos; at = xml.find('<', at + 1)) {
    const std::size_t end = xml.find('>', at);
    if (end == std::string::npos) return "a tag never ends";
    const std::string tag = xml.substr(at + 1, end - at - 1);
    if (tag.empty()) return "an empty tag";
    if (tag[0] == '?' || tag[0] == '!') continue;
    if (tag[0] == '/') {
      const std::string name = tag.substr(1);
      if (open.empty() || open.back() != name) return "</" + name + "> closes nothing open";
      open.pop_back();
    } else if (tag.back() != '/') {
      open.push_back(tag.substr(0, tag.find_first_of(" \n/")));
    }
    at = end;
  }
  return open.empty() ? "" : "<" + open.back() + "> never closed";
}

std::string group(const std::string& svg, const std::string& id) {
  const auto at = svg.find("id=\"" + id + "\"");
  if (at == std::string::npos) return "";
  return svg.substr(at, svg.find("</g>", at) - at);
}

std::vector<std::pair<double, double>> polygon_points(const std::string& text, const std::string& css_class) {
  std::vector<std::pair<double, double>> points;
  const auto at = text.find("<polygon class=\"" + css_class + "\"");
  if (at == std::string::npos) return points;
  const auto begin = text.find("points=\"", at) + 8;
  std::istringstream in(text.substr(begin, text.find('"', begin) - begin));
  for (std::string pair; in >> pair;) {
    const auto comma = pair.find(',');
    points.push_back({std::stod(pair.substr(0, comma)), std::stod(pair.substr(comma + 1))});
  }
  return points;
}

std::vector<std::string> attribute_of(const std::string& xml, const std::string& marker, const std::string& attribute) {
  std::vector<std::string> values;
  for (auto at = xml.find(marker); at != std::string::npos; at = xml.find(marker, at + 1)) {
    const auto begin = xml.rfind('<', at), end = xml.find('>', at);
    const std::string element = xml.substr(begin, end - begin);
    const auto key = element.find(" " + attribute + "=\"");
    if (key == std::string::npos) continue;
    const auto value = key + attribute.size() + 3;
    values.push_back(element.substr(value, element.find('"', value) - value));
  }
  return values;
}

}  // namespace partfeed::test
