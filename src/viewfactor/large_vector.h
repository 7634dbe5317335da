// Large result vectors without the page-fault bill. On the 2-core benchmark machine (a
// paravirtualised VM) the first touch of each 4 KiB page of fresh memory costs ~10 us, so
// filling a 357 MB vector took 0.9 s, as long as tracing all of the view-factor rays; the
// same vector on 2 MiB transparent huge pages took 45 ms (measured with a plain
// std::vector<float>::resize). So every vector of the view-factor results that can reach
// megabytes is reserved through here: fresh storage, advised for huge pages
// (madvise(2) MADV_HUGEPAGE, Linux's "transparent_hugepage/enabled = madvise" mode) before
// anything touches it, then filled by appending (no zeroing pass before the real values),
// or zero-filled where most of the zeros are results (the dense sky-patch rows). Elsewhere,
// or for small vectors, it is a plain reserve.
#pragma once

#include <algorithm>
#include <cstddef>
#include <iterator>
#include <span>
#include <vector>

namespace urbanray::viewfactor {

// The transparent huge page of x86-64 Linux.
inline constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;

// Hints that [data, data + bytes) will soon be written in full: the whole huge pages inside
// it. A no-op below one huge page.
void advise_huge_pages(void* data, std::size_t bytes);

// v.reserve(capacity) into freshly advised storage, keeping v's contents. From one huge page
// up, the storage is one huge page longer than asked (address space only: pages never
// written cost no memory), so that the advised huge pages cover all of the asked bytes but
// those before the first 2 MiB boundary, whatever the allocator's alignment: a 3 MB vector
// of the 4-box benchmark city otherwise often holds no aligned huge page at all, and its
// first writes fault 4 KiB at a time.
template <typename T>
void reserve_large(std::vector<T>& v, std::size_t capacity) {
  if (capacity <= v.capacity()) return;
  const std::size_t bytes = capacity * sizeof(T);
  const std::size_t padded =
      bytes >= kHugePageBytes ? capacity + kHugePageBytes / sizeof(T) + 1 : capacity;
  std::vector<T> grown;
  grown.reserve(padded);
  advise_huge_pages(grown.data(), padded * sizeof(T));
  grown.insert(grown.end(), std::make_move_iterator(v.begin()), std::make_move_iterator(v.end()));
  v.swap(grown);
}

// v.resize(size, value) into advised storage.
template <typename T>
void resize_large(std::vector<T>& v, std::size_t size, const T& value = T{}) {
  reserve_large(v, size);
  v.resize(size, value);
}

// Appends values, growing the capacity geometrically (in advised storage) when it is short.
template <typename T>
void append_large(std::vector<T>& v, std::span<const T> values) {
  if (v.size() + values.size() > v.capacity()) {
    reserve_large(v, std::max(v.size() + values.size(), 2 * v.capacity()));
  }
  v.insert(v.end(), values.begin(), values.end());
}

}  // namespace urbanray::viewfactor
