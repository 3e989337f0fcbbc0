#include "occnav/core/error.hpp"

#include <sstream>

namespace occnav {

std::string SourceLocation::describe() const {
  std::ostringstream s;
  s << (file.empty() ? "<input>" : file);
  if (line > 0) {
    s << ':' << line;
    if (column > 0) s << ':' << column;
  }
  if (!key_path.empty()) s << ": key '" << key_path << "'";
  return s.str();
}

}  // namespace occnav
