#pragma once
// Background work that must not slow the GUI: run at a lower scheduling
// priority (nice 10) with its parallel loops on one core fewer than the
// machine has. Apart from drape_runner.cpp because oneTBB's headers and
// Qt's `emit` macro do not mix.

#include <functional>

namespace toile::studio {

/// Runs `work` on the calling thread (whose priority stays lowered: give it
/// a thread of its own) in a oneTBB arena of hardware threads − 1 (at
/// least 1), every thread joining it lowered too.
void run_at_low_priority(const std::function<void()>& work);

}  // namespace toile::studio
