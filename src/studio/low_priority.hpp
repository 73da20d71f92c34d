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

/// Lowers the calling thread's scheduling priority to `nice` (Linux: per
/// thread; threads it starts later inherit it). The 3D view's render thread
/// runs at 5: above the simulation (10), below the GUI thread and the
/// display server (0), which must answer within 100 ms.
void lower_thread_priority(int nice);

}  // namespace toile::studio
