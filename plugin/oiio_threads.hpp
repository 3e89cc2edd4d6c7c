// SPDX-License-Identifier: Apache-2.0
// How the plugin's readers and writers use threads: as many as the ImageInput's or ImageOutput's
// threads() asks for, 0 deferring to OIIO's global "threads" attribute (whose 0 means one per
// core), and all but the calling thread taken from OIIO's own thread pool. The plugin starts no
// thread of its own, so an idle plugin runs none of its code, and a host's thread count stays
// what its OIIO settings make it however many files are open.
#pragma once

#include <memory>

#include "radiance/executor.hpp"

namespace radiance_plugin {

// The threads a read or write may use, the caller's included, given threads() of its object.
int thread_count(int own_setting);

// Hands helper work to OIIO's default thread pool.
std::shared_ptr<radiance::Executor> oiio_executor();

}  // namespace radiance_plugin
