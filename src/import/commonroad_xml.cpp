#include "commonroad_xml.hpp"

#include "occnav/scenario/yaml_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace occnav::commonroad {

XmlFile::XmlFile(const std::string& text, std::string file) : file_(std::move(file)) {
  line_starts_.push_back(0);
  for (std::size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') line_starts_.push_back(static_cast<std::ptrdiff_t>(i + 1));
}

SourceLocation XmlFile::at_offset(std::ptrdiff_t offset) const {
  SourceLocation where;
  where.file = file_;
  if (offset < 0) return where;
  const auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
  where.line = static_cast<int>(it - line_starts_.begin());
  where.column = static_cast<int>(offset - *(it - 1)) + 1;
  return where;
}

SourceLocation XmlFile::at(const pugi::xml_node& n) const {
  SourceLocation where = at_offset(n.offset_debug());
  // The element path, e.g. "commonRoad/dynamicObstacle[id=42]/trajectory/state".
  std::string path;
  for (pugi::xml_node p = n; p && p.type() == pugi::node_element; p = p.parent()) {
    std::string part = p.name();
    if (const pugi::xml_attribute id = p.attribute("id")) part += std::string("[id=") + id.value() + "]";
    path = path.empty() ? part : part + "/" + path;
  }
  where.key_path = path;
  return where;
}

void XmlFile::fail(const pugi::xml_node& n, const std::string& message) const { throw InputError(at(n), message); }

pugi::xml_node XmlFile::child(const pugi::xml_node& n, const char* name) const {
  const pugi::xml_node c = n.child(name);
  if (!c) fail(n, std::string("missing required element <") + name + ">");
  return c;
}

double XmlFile::number(const pugi::xml_node& n) const {
  const char* text = n.child_value();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text, &end);
  while (end != nullptr && (*end == ' ' || *end == '\n' || *end == '\t' || *end == '\r')) ++end;
  if (end == text || end == nullptr || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    fail(n, std::string("expected a finite number, got \"") + text + "\"");
  return v;
}

double XmlFile::exact_or_middle(const pugi::xml_node& n, bool* interval, double* half_width) const {
  if (interval) *interval = false;
  if (half_width) *half_width = 0.0;
  if (const pugi::xml_node e = n.child("exact")) return number(e);
  const double a = number(n, "intervalStart"), b = number(n, "intervalEnd");
  if (b < a) fail(n, "intervalEnd " + format_number(b) + " is below intervalStart " + format_number(a));
  if (interval) *interval = true;
  if (half_width) *half_width = 0.5 * (b - a);
  return 0.5 * (a + b);
}

std::vector<Shape> read_shapes(const XmlFile& f, const pugi::xml_node& shape) {
  std::vector<Shape> out;
  const pugi::xml_node group = shape.child("shapeGroup") ? shape.child("shapeGroup") : shape;
  for (const pugi::xml_node& s : group.children()) {
    if (s.type() != pugi::node_element) continue;
    const std::string name = s.name();
    Shape sh;
    if (name == "rectangle") {
      sh.kind = Shape::Kind::kRectangle;
      sh.length = f.number(s, "length");
      sh.width = f.number(s, "width");
      if (!(sh.length > 0.0) || !(sh.width > 0.0)) f.fail(s, "a rectangle needs a positive length and width");
      if (s.child("orientation")) sh.orientation = f.number(s, "orientation");
      if (s.child("center")) sh.center = f.point(s.child("center"));
    } else if (name == "circle") {
      sh.kind = Shape::Kind::kCircle;
      sh.radius = f.number(s, "radius");
      if (!(sh.radius > 0.0)) f.fail(s, "a circle needs a positive radius");
      if (s.child("center")) sh.center = f.point(s.child("center"));
    } else if (name == "polygon") {
      sh.kind = Shape::Kind::kPolygon;
      for (const pugi::xml_node& p : s.children("point")) sh.vertices.push_back(f.point(p));
      if (sh.vertices.size() < 3) f.fail(s, "a polygon needs at least 3 points, got " + std::to_string(sh.vertices.size()));
    } else {
      f.fail(s, "unknown shape <" + name + ">: expected rectangle, circle or polygon");
    }
    out.push_back(std::move(sh));
  }
  if (out.empty()) f.fail(shape, "a <shape> without a rectangle, circle or polygon");
  return out;
}

}  // namespace occnav::commonroad
