// No heap allocation inside solve() after set-up: global operator new is replaced in this test
// program and counts calls while `g_counting` is on (Drake's LimitMalloc idea).
#include "occnav/solver/consensus_solver.hpp"
#include "solver_test_problems.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};

void* counted_alloc(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* counted_aligned_alloc(std::size_t n, std::align_val_t a) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  const std::size_t al = static_cast<std::size_t>(a);
  if (void* p = std::aligned_alloc(al, (n + al - 1) / al * al)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t n) { return counted_alloc(n); }
void* operator new[](std::size_t n) { return counted_alloc(n); }
void* operator new(std::size_t n, std::align_val_t a) { return counted_aligned_alloc(n, a); }
void* operator new[](std::size_t n, std::align_val_t a) { return counted_aligned_alloc(n, a); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace occnav::solver {
namespace {

long allocations_during_solves(bool parallel, int steps) {
  SolverOptions o;
  o.parallel = parallel;
  ConsensusSolver s(o);
  ProblemSpec p = testing::three_branch(10);
  s.solve(p);  // warm-up: set-up and first (cold) solve, TBB worker start-up
  long total = 0;
  for (int i = 0; i < steps; ++i) {
    testing::advance(p, s);
    g_allocations = 0;
    g_counting = true;
    const SolveReport& r = s.solve(p);
    g_counting = false;
    total += g_allocations.load();
    EXPECT_TRUE(r.finite);
  }
  // A cold solve after reset() must not allocate either.
  s.reset();
  g_allocations = 0;
  g_counting = true;
  s.solve(p);
  g_counting = false;
  return total + g_allocations.load();
}

TEST(NoAllocation, CounterSeesAllocations) {
  g_allocations = 0;
  g_counting = true;
  auto* v = new std::vector<int>(100);
  g_counting = false;
  delete v;
  EXPECT_GE(g_allocations.load(), 2);
}

TEST(NoAllocation, SerialSolveDoesNotAllocate) { EXPECT_EQ(allocations_during_solves(false, 5), 0); }

TEST(NoAllocation, ParallelSolveDoesNotAllocate) { EXPECT_EQ(allocations_during_solves(true, 5), 0); }

}  // namespace
}  // namespace occnav::solver
