// Work split into chunks that run in parallel but hand their results over in chunk order,
// so a result can be appended to one output in the order a serial loop would have written
// it: bit-identical output for any thread count, no per-chunk result storage kept to the
// end, and the appending overlaps other chunks' work. A tbb::parallel_pipeline of three
// stages (chunk numbers in order; produce in parallel; consume one at a time, in order).
#pragma once

#include <tbb/parallel_pipeline.h>
#include <tbb/task_arena.h>

#include <cstddef>

namespace urbanray::viewfactor {

// At most this many chunks are in flight: every thread busy plus as many waiting to be
// consumed.
inline std::size_t chunk_slot_count() {
  return 2 * static_cast<std::size_t>(tbb::this_task_arena::max_concurrency());
}

// For each chunk c of [0, chunk_count): produce(slot, c) in parallel, then consume(slot, c)
// one chunk at a time in increasing c. slot = c % slot_count is free for chunk c: at most
// slot_count chunks are in flight and they are consumed in order, so chunk c - slot_count
// was consumed before chunk c started. Buffers indexed by slot are thus reused safely.
template <typename Produce, typename Consume>
void for_each_chunk_in_order(std::size_t chunk_count, std::size_t slot_count,
                             const Produce& produce, const Consume& consume) {
  if (chunk_count == 0) return;
  std::size_t next = 0;
  tbb::parallel_pipeline(
      slot_count,
      tbb::make_filter<void, std::size_t>(tbb::filter_mode::serial_in_order,
                                          [&](tbb::flow_control& control) -> std::size_t {
                                            if (next == chunk_count) {
                                              control.stop();
                                              return 0;
                                            }
                                            return next++;
                                          }) &
          tbb::make_filter<std::size_t, std::size_t>(tbb::filter_mode::parallel,
                                                     [&](std::size_t chunk) {
                                                       produce(chunk % slot_count, chunk);
                                                       return chunk;
                                                     }) &
          tbb::make_filter<std::size_t, void>(
              tbb::filter_mode::serial_in_order,
              [&](std::size_t chunk) { consume(chunk % slot_count, chunk); }));
}

}  // namespace urbanray::viewfactor
