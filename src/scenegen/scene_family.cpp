#include "occnav/scenegen/scene_family.hpp"

#include "occnav/core/error.hpp"

namespace occnav {

const std::vector<std::string>& SceneFamily::names() {
  static const std::vector<std::string> kNames{"corridor", "crossing", "robust", "dense"};
  return kNames;
}

SceneFamily SceneFamily::named(const std::string& name, const std::string& where) {
  for (const auto& n : names())
    if (n == name) {
      SceneFamily f;
      f.name_ = name;
      return f;
    }
  std::string known;
  for (const auto& n : names()) known += (known.empty() ? "" : ", ") + n;
  throw InputError(where + ": unknown generator family '" + name + "' (known: " + known + ")");
}

void SceneFamily::set(const std::string& key, const std::string& text, const std::string& where) {
  if (name_ == "crossing") crossing_.set(key, text, where);
  else if (name_ == "dense") dense_.set(key, text, where);
  else if (name_ == "robust") robust_.set(key, text, where);
  else corridor_.set(key, text, where);
}

void SceneFamily::validate(const std::string& where) const {
  if (name_ == "crossing") crossing_.validate(where);
  else if (name_ == "dense") dense_.validate(where);
  else if (name_ == "robust") robust_.validate(where);
  else corridor_.validate(where);
}

Scenario SceneFamily::generate(std::uint64_t seed) const {
  if (name_ == "robust") return generate_robust(robust_, seed);
  if (name_ == "dense") return generate_dense(dense_, seed);
  return name_ == "crossing" ? generate_crossing(crossing_, seed) : generate_corridor(corridor_, seed);
}

}  // namespace occnav
