// The unilateral contact set's loop (sim/physics/unilateral.hpp's active_set): which feet it
// releases and re-admits, in which order, and what it returns when the sets cycle. Python reaches
// it only through a whole contact solve; here each solve is a table of forces.
#include <doctest.h>

#include <map>
#include <vector>

#include "sim/physics/unilateral.hpp"

namespace stickinsect {
namespace {

/// Normals +z for n feet.
FootMatrix upward(int n) {
  FootMatrix normals = FootMatrix::Zero(n, 3);
  normals.col(2).setOnes();
  return normals;
}

/// A solve that looks its normal forces and motions up by the active set: each set's row of
/// (force_z, motion_z) per foot, and counts the sets it was asked for.
struct TableSolve {
  std::map<Mask, std::vector<std::pair<double, double>>> table;
  std::vector<Mask> asked;
  void operator()(const Mask& active, SetSolution<int>& out) {
    asked.push_back(active);
    const auto& rows = table.at(active);
    const auto n = static_cast<Eigen::Index>(rows.size());
    out.force = FootMatrix::Zero(n, 3);
    out.motion = FootMatrix::Zero(n, 3);
    for (Eigen::Index k = 0; k < n; ++k) {
      out.force(k, 2) = rows[static_cast<std::size_t>(k)].first;
      out.motion(k, 2) = rows[static_cast<std::size_t>(k)].second;
    }
    out.payload = static_cast<int>(asked.size());
  }
};

}  // namespace

TEST_CASE("a set where no foot pulls is solved once and kept") {
  TableSolve solve{{{{true, true, true}, {{1.0, 0.0}, {2.0, 0.0}, {3.0, 0.0}}}}, {}};
  const auto [mask, solution] = active_set<int>(Mask{true, true, true}, solve, upward(3), 1e-9, 1e-9);
  CHECK(mask == Mask{true, true, true});
  CHECK(solve.asked.size() == 1);
  CHECK(solution.payload == 1);
}

TEST_CASE("the most pulling foot is released first, one at a time") {
  TableSolve solve{{{{true, true, true}, {{-1.0, 0.0}, {-3.0, 0.0}, {2.0, 0.0}}},
                    {{true, false, true}, {{-0.5, 0.0}, {0.0, 0.0}, {2.0, 0.0}}},
                    {{false, false, true}, {{0.0, 0.0}, {0.0, 0.0}, {2.0, 0.0}}}},
                   {}};
  const auto [mask, solution] = active_set<int>(Mask{true, true, true}, solve, upward(3), 1e-9, 1e-9);
  CHECK(mask == Mask{false, false, true});
  REQUIRE(solve.asked.size() == 3);
  CHECK(solve.asked[1] == Mask{true, false, true});  // foot 1 (-3) before foot 0 (-1)
  CHECK(solution.payload == 3);
}

TEST_CASE("a released foot whose motion would penetrate is re-admitted") {
  TableSolve solve{{{{true, true, true}, {{1.0, 0.0}, {-2.0, 0.0}, {-1.0, 0.0}}},
                    {{true, false, true}, {{1.0, 0.0}, {0.0, 0.0}, {-1.0, 0.0}}},
                    {{true, false, false}, {{1.0, 0.0}, {0.0, -2.0}, {0.0, 0.5}}},
                    {{true, true, false}, {{1.0, 0.0}, {1.0, 0.0}, {0.0, 0.0}}}},
                   {}};
  const auto [mask, solution] = active_set<int>(Mask{true, true, true}, solve, upward(3), 1e-9, 1e-9);
  CHECK(mask == Mask{true, true, false});
  CHECK(solution.payload == 4);
}

TEST_CASE("a foot that was no candidate is never admitted") {
  TableSolve solve{{{{true, false}, {{1.0, 0.0}, {0.0, -5.0}}}}, {}};
  const auto [mask, solution] = active_set<int>(Mask{true, false}, solve, upward(2), 1e-9, 1e-9);
  CHECK(mask == Mask{true, false});
  CHECK(solve.asked.size() == 1);
}

TEST_CASE("forces within the tolerance do not count as pulling") {
  TableSolve solve{{{{true, true}, {{-1e-12, 0.0}, {1.0, 0.0}}}}, {}};
  const auto [mask, solution] = active_set<int>(Mask{true, true}, solve, upward(2), 1e-9, 1e-9);
  CHECK(mask == Mask{true, true});
  CHECK(solution.payload == 1);
}

TEST_CASE("on a cycle the set with the least pulling is returned") {
  // {1,1} pulls at foot 0 -> {0,1}, whose foot 0 penetrates -> {1,1} again: a cycle of two.
  TableSolve solve{{{{true, true}, {{-0.25, 0.0}, {1.0, 0.0}}}, {{false, true}, {{0.0, -1.0}, {1.0, 0.0}}}}, {}};
  const auto [mask, solution] = active_set<int>(Mask{true, true}, solve, upward(2), 1e-9, 1e-9);
  CHECK(solve.asked.size() == 2);
  // merits: {1,1} pulls 0.25, penetrates 0; {0,1} pulls 0, penetrates 1: the least pulling wins.
  CHECK(mask == Mask{false, true});
  CHECK(solution.payload == 2);
}

}  // namespace stickinsect
