// Robustness: thousands of byte-level mutations of scenarios/paper.yaml either load or throw
// InputError — never another exception type, never a crash (run it under OCCNAV_SANITIZE too).
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>

#include "occnav/scenario/loader.hpp"

using namespace occnav;

namespace {

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A fixed 64-bit LCG (Knuth's MMIX constants), so the mutations are the same on every run.
struct Lcg {
  std::uint64_t state;
  std::uint64_t next() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return state >> 33;
  }
};

}  // namespace

TEST(Mutation, MutatedScenariosOnlyEverThrowInputError) {
  const std::string original = read_all(std::string(OCCNAV_SOURCE_DIR) + "/scenarios/paper.yaml");
  ASSERT_FALSE(original.empty());
  // Characters that matter to YAML and to the loader.
  const std::string alphabet = ":-[]{},#&*!|>'\"%@` \t\n0123456789.eE+naif~";
  Lcg rng{12345};
  int accepted = 0, rejected = 0;
  for (int trial = 0; trial < 600; ++trial) {
    std::string text = original;
    const int edits = 1 + static_cast<int>(rng.next() % 4);
    for (int e = 0; e < edits && !text.empty(); ++e) {
      const std::size_t at = rng.next() % text.size();
      const char ch = alphabet[rng.next() % alphabet.size()];
      switch (rng.next() % 3) {
        case 0: text[at] = ch; break;
        case 1: text.insert(text.begin() + static_cast<std::ptrdiff_t>(at), ch); break;
        default: text.erase(at, 1 + rng.next() % 8); break;
      }
    }
    try {
      (void)load_scenario_text(text, "mutant.yaml");
      ++accepted;
    } catch (const InputError& err) {
      ++rejected;
      EXPECT_EQ(std::string(err.what()).rfind("mutant.yaml", 0), 0u) << err.what();
    } catch (const std::exception& err) {
      ADD_FAILURE() << "trial " << trial << ": non-InputError exception: " << err.what() << "\n" << text;
    }
  }
  EXPECT_GT(rejected, 0);
  EXPECT_GT(accepted + rejected, 0);
}
