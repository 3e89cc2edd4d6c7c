// SPDX-License-Identifier: Apache-2.0
#include "allocation_probe.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

namespace radiance::hostile {
namespace {
std::atomic<bool> recording{false};
std::atomic<size_t> largest_seen{0};

void note(size_t n) {
    if (!recording.load(std::memory_order_relaxed)) return;
    size_t seen = largest_seen.load(std::memory_order_relaxed);
    while (n > seen && !largest_seen.compare_exchange_weak(seen, n)) {}
}
}  // namespace

AllocationProbe::AllocationProbe() {
    largest_seen = 0;
    recording = true;
}
AllocationProbe::~AllocationProbe() { recording = false; }
size_t AllocationProbe::largest() const { return largest_seen.load(); }

}  // namespace radiance::hostile

void* operator new(std::size_t n) {
    radiance::hostile::note(n);
    if (void* p = std::malloc(n ? n : 1)) return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
