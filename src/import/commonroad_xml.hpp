// Private to the importer: the parts of a CommonRoad document the mapping uses, read with
// pugixml into plain values, each with the place in the file it came from.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <pugixml.hpp>

#include "occnav/core/error.hpp"
#include "occnav/core/geometry.hpp"

namespace occnav::commonroad {

// Converts pugixml byte offsets to 1-based line and column, and reads typed values with errors
// that name file, line, column and element.
class XmlFile {
 public:
  XmlFile(const std::string& text, std::string file);
  SourceLocation at(const pugi::xml_node& n) const;
  SourceLocation at_offset(std::ptrdiff_t offset) const;
  [[noreturn]] void fail(const pugi::xml_node& n, const std::string& message) const;
  // The required child element `name` of `n`.
  pugi::xml_node child(const pugi::xml_node& n, const char* name) const;
  // The number in the text of `n` (finite).
  double number(const pugi::xml_node& n) const;
  double number(const pugi::xml_node& n, const char* child_name) const { return number(child(n, child_name)); }
  Vec2 point(const pugi::xml_node& n) const { return {number(n, "x"), number(n, "y")}; }
  // <exact>v</exact>, or the middle of <intervalStart>/<intervalEnd> (`interval` set true).
  double exact_or_middle(const pugi::xml_node& n, bool* interval = nullptr, double* half_width = nullptr) const;
  const std::string& file() const { return file_; }
  void set_root(const pugi::xml_node& r) { root_ = r; }
  pugi::xml_node root() const { return root_; }

 private:
  std::string file_;
  std::vector<std::ptrdiff_t> line_starts_;
  pugi::xml_node root_;
};

// A shape in its own frame (CommonRoad: rectangle with length along x, circle, polygon).
struct Shape {
  enum class Kind { kRectangle, kCircle, kPolygon } kind = Kind::kRectangle;
  double length = 0.0, width = 0.0, orientation = 0.0, radius = 0.0;
  Vec2 center;
  std::vector<Vec2> vertices;
};

// <shape> children (several in a <shapeGroup>).
std::vector<Shape> read_shapes(const XmlFile& f, const pugi::xml_node& shape);

}  // namespace occnav::commonroad
