#include "occnav/core/temp_dir.hpp"

#include <stdlib.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "occnav/core/error.hpp"

namespace occnav {

TempDir::TempDir(const std::string& tag) {
  std::string pattern = (std::filesystem::temp_directory_path() / ("occnav-" + tag + "-XXXXXX")).string();
  if (!mkdtemp(pattern.data()))
    throw InputError("cannot create a temporary folder: " + std::string(std::strerror(errno)));
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

}  // namespace occnav
