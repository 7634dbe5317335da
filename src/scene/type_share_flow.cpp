#include "scene/type_share_flow.h"

#include <algorithm>
#include <deque>
#include <limits>
#include <utility>

#include "core/check.h"

namespace urbanray::scene {
namespace {

constexpr std::size_t kUnvisited = std::numeric_limits<std::size_t>::max();

}  // namespace

TypeShareFlow::TypeShareFlow(std::vector<std::vector<bool>> admits)
    : admits_(std::move(admits)),
      types_(admits_.size()),
      classes_(admits_.empty() ? 0 : admits_.front().size()) {
  for (const auto& row : admits_) UR_CHECK_EQ(row.size(), classes_, "one admits entry per class");
}

std::size_t TypeShareFlow::maximise(std::span<const std::size_t> targets,
                                    std::span<const std::size_t> class_sizes) {
  UR_CHECK(targets.size() == types_ && class_sizes.size() == classes_,
           "one target per type and one size per class");
  targets_.assign(targets.begin(), targets.end());
  sizes_.assign(class_sizes.begin(), class_sizes.end());
  type_out_.assign(types_, 0);
  class_in_.assign(classes_, 0);
  flow_.assign(types_ * classes_, 0);
  std::size_t total = 0;
  while (const std::size_t pushed = augment()) total += pushed;
  return total;
}

// Nodes: 0 the source, 1 + g type g, 1 + G + k class k, 1 + G + K the sink. Residual edges:
// source -> g while g is below its target; g -> k (unbounded) where g admits k; k -> g where
// g has flow into k (undoing it); k -> sink while k has buildings left.
std::size_t TypeShareFlow::augment() {
  const std::size_t source = 0, first_type = 1, first_class = 1 + types_;
  const std::size_t sink = first_class + classes_;
  std::vector<std::size_t> parent(sink + 1, kUnvisited);
  std::deque<std::size_t> queue{source};
  parent[source] = source;
  const auto visit = [&](std::size_t node, std::size_t from) {
    if (parent[node] != kUnvisited) return;
    parent[node] = from;
    queue.push_back(node);
  };
  // Step 1: breadth-first search for a shortest augmenting path.
  while (!queue.empty() && parent[sink] == kUnvisited) {
    const std::size_t node = queue.front();
    queue.pop_front();
    if (node == source) {
      for (std::size_t g = 0; g < types_; ++g) {
        if (type_out_[g] < targets_[g]) visit(first_type + g, node);
      }
    } else if (node < first_class) {
      const std::size_t g = node - first_type;
      for (std::size_t k = 0; k < classes_; ++k) {
        if (admits_[g][k]) visit(first_class + k, node);
      }
    } else {
      const std::size_t k = node - first_class;
      if (class_in_[k] < sizes_[k]) visit(sink, node);
      for (std::size_t g = 0; g < types_; ++g) {
        if (flow(g, k) > 0) visit(first_type + g, node);
      }
    }
  }
  if (parent[sink] == kUnvisited) return 0;

  // Step 2: the path alternates source, type, class, (type, class)..., sink; its bottleneck
  // is the least of the source and sink edges' room and the flows it undoes.
  std::size_t pushed = sizes_[parent[sink] - first_class] - class_in_[parent[sink] - first_class];
  for (std::size_t node = parent[sink]; node != source; node = parent[node]) {
    const std::size_t from = parent[node];
    if (from == source) {
      const std::size_t g = node - first_type;
      pushed = std::min(pushed, targets_[g] - type_out_[g]);
    } else if (node < first_class) {  // class `from` -> type `node`: undoing flow
      pushed = std::min(pushed, flow(node - first_type, from - first_class));
    }
  }
  // Step 3: push it.
  class_in_[parent[sink] - first_class] += pushed;
  for (std::size_t node = parent[sink]; node != source; node = parent[node]) {
    const std::size_t from = parent[node];
    if (from == source) {
      type_out_[node - first_type] += pushed;
    } else if (node < first_class) {
      flow_at(node - first_type, from - first_class) -= pushed;
    } else {
      flow_at(from - first_type, node - first_class) += pushed;
    }
  }
  return pushed;
}

std::vector<bool> TypeShareFlow::blocking_types() const {
  std::vector<bool> type_reached(types_, false), class_reached(classes_, false);
  std::deque<std::size_t> type_queue;
  for (std::size_t g = 0; g < types_; ++g) {
    if (type_out_[g] < targets_[g]) {
      type_reached[g] = true;
      type_queue.push_back(g);
    }
  }
  while (!type_queue.empty()) {
    const std::size_t g = type_queue.front();
    type_queue.pop_front();
    for (std::size_t k = 0; k < classes_; ++k) {
      if (!admits_[g][k] || class_reached[k]) continue;
      class_reached[k] = true;
      for (std::size_t h = 0; h < types_; ++h) {
        if (flow(h, k) > 0 && !type_reached[h]) {
          type_reached[h] = true;
          type_queue.push_back(h);
        }
      }
    }
  }
  return type_reached;
}

bool TypeShareFlow::take(std::size_t type, std::size_t building_class) {
  UR_CHECK(type < types_ && building_class < classes_, "type and class in range");
  UR_CHECK(targets_[type] > 0 && sizes_[building_class] > 0 && admits_[type][building_class],
           "a type takes only buildings it admits and still wants");
  // Step 1: find a class `end` where `type` has flow, reached from building_class through
  // other types' flow: class c -> type h (flow h->c > 0) -> any class h admits.
  std::size_t end = kUnvisited;
  if (flow(type, building_class) > 0) {
    end = building_class;
  } else {
    std::vector<std::size_t> parent_class(classes_, kUnvisited), parent_type(classes_, kUnvisited);
    parent_class[building_class] = building_class;
    std::deque<std::size_t> queue{building_class};
    while (!queue.empty() && end == kUnvisited) {
      const std::size_t c = queue.front();
      queue.pop_front();
      for (std::size_t h = 0; h < types_ && end == kUnvisited; ++h) {
        if (h == type || flow(h, c) == 0) continue;
        for (std::size_t next = 0; next < classes_; ++next) {
          if (!admits_[h][next] || parent_class[next] != kUnvisited) continue;
          parent_class[next] = c;
          parent_type[next] = h;
          if (flow(type, next) > 0) {
            end = next;
            break;
          }
          queue.push_back(next);
        }
      }
    }
    if (end == kUnvisited) return false;
    // Step 2: each type on the path moves one unit from the class before it to the class
    // after it; classes on the way keep their totals.
    for (std::size_t c = end; c != building_class; c = parent_class[c]) {
      flow_at(parent_type[c], c) += 1;
      flow_at(parent_type[c], parent_class[c]) -= 1;
    }
  }
  // Step 3: `type` gives up one unit at `end`; the taken building leaves building_class.
  flow_at(type, end) -= 1;
  type_out_[type] -= 1;
  targets_[type] -= 1;
  class_in_[building_class] -= 1;
  sizes_[building_class] -= 1;
  return true;
}

}  // namespace urbanray::scene
