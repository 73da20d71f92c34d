#include "studio/low_priority.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <thread>

#include <tbb/task_arena.h>
#include <tbb/task_scheduler_observer.h>

namespace toile::studio {
namespace {

constexpr int kNice = 10;

void lower_priority() {
  lower_thread_priority(kNice);
}

// Lowers the priority of every thread that joins the arena.
class LowPriorityObserver : public tbb::task_scheduler_observer {
 public:
  explicit LowPriorityObserver(tbb::task_arena& arena) : tbb::task_scheduler_observer(arena) {
    observe(true);
  }
  ~LowPriorityObserver() override { observe(false); }
  void on_scheduler_entry(bool) override { lower_priority(); }
};

}  // namespace

void lower_thread_priority(int nice) {
  // Linux: nice is per thread.
  setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), nice);
}

void run_at_low_priority(const std::function<void()>& work) {
  lower_priority();
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  tbb::task_arena arena(std::max(1, cores - 1));
  arena.initialize();
  LowPriorityObserver observer(arena);
  arena.execute(work);
}

}  // namespace toile::studio
