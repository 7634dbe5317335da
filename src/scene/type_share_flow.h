// The transportation network behind the city assignment's rules (city_assignment.h): types
// on one side, each wanting a target number of buildings; building classes on the other (the
// buildings admitted by exactly the same types), each holding some buildings; an edge where
// a type admits a class. A maximum flow (Edmonds & Karp, "Theoretical improvements in
// algorithmic efficiency for network flow problems", J. ACM 19(2), 1972: shortest augmenting
// paths by breadth-first search) says whether every target can be met, and when not, which
// types block (the source side of a minimum cut: Ford & Fulkerson, "Maximal flow through a
// network", 1956). The network is small (types x classes), whatever the number of buildings.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace urbanray::scene {

class TypeShareFlow {
 public:
  // admits[g][k]: type g may take buildings of class k. Every row has the same length.
  explicit TypeShareFlow(std::vector<std::vector<bool>> admits);

  // A maximum flow from types (at most targets[g] each) to classes (at most class_sizes[k]
  // each); returns its value. Replaces any earlier flow.
  std::size_t maximise(std::span<const std::size_t> targets,
                       std::span<const std::size_t> class_sizes);
  // After maximise: the types reachable from the source in the residual network, i.e. the
  // source side of the minimum cut; a type left short of its target is always among them.
  std::vector<bool> blocking_types() const;

  std::size_t flow(std::size_t type, std::size_t building_class) const {
    return flow_[type * classes_ + building_class];
  }

  // For a flow that meets every target and fills every class exactly: type g takes one
  // building of class k, and the flow is changed to one that meets the remaining targets
  // with the remaining buildings (g's target and k's size each one less), moving other
  // types' units along an alternating path when g has no flow into k. Returns false, and
  // changes nothing, when no such flow exists (then g must not take a building of class k).
  bool take(std::size_t type, std::size_t building_class);

 private:
  std::size_t& flow_at(std::size_t type, std::size_t building_class) {
    return flow_[type * classes_ + building_class];
  }
  // One breadth-first search for an augmenting path; returns the amount pushed (0: none).
  std::size_t augment();

  std::vector<std::vector<bool>> admits_;
  std::size_t types_ = 0;
  std::size_t classes_ = 0;
  std::vector<std::size_t> targets_, sizes_;
  std::vector<std::size_t> type_out_, class_in_;
  std::vector<std::size_t> flow_;  // [type * classes_ + class]
};

}  // namespace urbanray::scene
