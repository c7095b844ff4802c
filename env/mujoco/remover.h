// How the MuJoCo world takes an object out, and what its actions cost: the world holds one Remover, chosen by the
// options' removal strategy (ScriptedRemover: a scripted slide, costs by the cost model, looks free; ArmRemover in
// manipulation/: the PR2's arm, costs the seconds the robot moves). The world keeps the seen and removed
// bookkeeping and looks again after a removal; a remover moves the object out with the physics running.
#pragma once

#include <cstdint>

#include "env/world.h"

namespace rummage {

class Remover {
 public:
  virtual ~Remover() = default;
  // A new episode from the state the world just reset to.
  virtual void Reset(uint64_t seed) = 0;
  // What looking into container c costs from where the last action left the robot.
  virtual double LookCost(int c) const = 0;
  // The look into c was made: what it took (info's motion, for a remover that charges motion).
  virtual void Looked(int c, StepInfo* info) = 0;
  // What removing object o (an object of the domain) costs; +infinity when it cannot be taken out.
  virtual double Cost(int o) const = 0;
  // Takes object o out (o seen, with nothing in front of it, as Domain::RemovalRefusal allows) and puts it down on
  // the side table, filling in result's cost and info (disturbance_m, and what the remover reports). False with
  // *result the refusal, the world as it was, when it cannot.
  virtual bool Remove(int o, StepResult* result) = 0;
  // While Remove moves a hand (an arm's removal, as its physics frames are handed out): that hand's tool body;
  // -1 otherwise. A video aims its cameras at it.
  virtual int MovingHandBody() const { return -1; }
};

}  // namespace rummage
