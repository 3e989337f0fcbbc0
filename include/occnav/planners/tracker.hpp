// `tracker`: pure pursuit along the scenario's reference path at the reference speed, blind to
// obstacles. It proves the simulation loop and is a sanity baseline (it collides when a block
// stands on the path).
#pragma once

#include "occnav/planners/registry.hpp"

namespace occnav {

PlannerInfo tracker_info();

class TrackerPlanner final : public Planner {
 public:
  explicit TrackerPlanner(ParamSet params) : Planner(std::move(params)) {}
  std::string name() const override { return "tracker"; }

 protected:
  void do_plan(const Observation& obs, Plan& out) override;
};

}  // namespace occnav
