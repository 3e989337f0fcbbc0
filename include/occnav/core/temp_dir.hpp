// A fresh temporary folder, removed with its content when the object goes out of scope.
#pragma once

#include <string>

namespace occnav {

class TempDir {
 public:
  // Creates <system temp dir>/occnav-<tag>-XXXXXX; throws InputError when it cannot.
  explicit TempDir(const std::string& tag);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace occnav
