#include "occnav/core/error.hpp"

namespace occnav {

std::string SourceLocation::describe() const {
  std::string s = file.empty() ? std::string("<input>") : file;
  if (line > 0) {
    s += ":" + std::to_string(line);
    if (column > 0) s += ":" + std::to_string(column);
  }
  if (!key_path.empty()) s += ": key '" + key_path + "'";
  return s;
}

}  // namespace occnav
