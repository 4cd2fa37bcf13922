#include "search/interleaving.hpp"

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <new>
#include <stdexcept>
#include <thread>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace artiplan::search::detail {

namespace {

constexpr std::size_t scheduler = static_cast<std::size_t>(-1);

/// The baton: whoever holds `turn` runs; everyone else waits on the condition variable.
struct Baton {
  std::mutex mutex;
  std::condition_variable changed;
  std::size_t turn = scheduler;

  void hand_to(std::size_t next) {
    {
      std::lock_guard lock(mutex);
      turn = next;
    }
    changed.notify_all();
  }
  void wait_for(std::size_t me) {
    std::unique_lock lock(mutex);
    changed.wait(lock, [&] { return turn == me; });
  }
};

struct Running {
  const Stage* stage = nullptr;
  std::unique_ptr<LimitGuard> guard;
  SearchOptions options;
  std::thread thread;
  bool started = false;
  bool finished = false;
  bool cancelled = false;
  Outcome outcome;
  std::exception_ptr error;
  StageStatistics report;
  Clock::time_point turn_start;
};

int failure_rank(const Outcome& o) {
  switch (o.status) {
    case Status::time_limit:
      return 0;
    case Status::memory_limit:
      return 1;
    case Status::unsolvable:
      return 2;  // an incomplete stage's "no plan"
    default:
      return 3;
  }
}

}  // namespace

Outcome run_interleaved(const EngineInput& in, const std::vector<Stage>& stages, double growth) {
  Baton baton;
  std::vector<Running> running(stages.size());
  for (std::size_t i = 0; i < stages.size(); ++i) {
    running[i].stage = &stages[i];
    running[i].report.engine = stages[i].name;
  }
  auto body = [&](std::size_t i) {
    Running& r = running[i];
    baton.wait_for(i);
    try {
      const EngineInput input{in.task, in.generator, r.options, *r.guard, in.context, in.settings};
      r.outcome = r.stage->run(input);
    } catch (const std::bad_alloc&) {
      r.outcome = Outcome{};
      r.outcome.status = Status::memory_limit;
      r.outcome.message = "out of memory";
    } catch (const std::length_error& e) {
      r.outcome = Outcome{};
      r.outcome.status = Status::memory_limit;
      r.outcome.message = e.what();
    } catch (...) {
      r.error = std::current_exception();
    }
    r.finished = true;
#if defined(__GLIBC__)
    // The stage's data is gone: give the pages back, so that the resident set the next stages are measured by
    // drops too (glibc keeps freed small blocks otherwise).
    if (r.outcome.status == Status::memory_limit) malloc_trim(0);
#endif
    baton.hand_to(scheduler);
  };
  // Gives stage i one turn of `seconds` and waits until it pauses or ends.
  auto turn = [&](std::size_t i, double seconds) {
    Running& r = running[i];
    r.turn_start = Clock::now();
    if (!r.started) {
      r.options = in.options;
      r.options.limits.time_seconds = in.guard.remaining();
      r.guard = std::make_unique<LimitGuard>(r.options.limits, in.options.observer, in.guard.statistics());
      r.guard->set_turns([&baton, &r, i] {
        r.report.seconds += std::chrono::duration<double>(Clock::now() - r.turn_start).count();
        baton.hand_to(scheduler);
        baton.wait_for(i);
        r.turn_start = Clock::now();
        return !r.cancelled;
      });
    }
    const auto slice = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
    r.guard->set_slice_end(r.cancelled ? Clock::now() : Clock::now() + slice);
    ++r.report.turns;
    const std::uint64_t expanded_before = in.guard.statistics().expanded;
    baton.hand_to(i);
    if (!r.started) {
      r.started = true;
      r.thread = std::thread(body, i);
    }
    baton.wait_for(scheduler);
    r.report.expanded += in.guard.statistics().expanded - expanded_before;
    if (r.finished) {
      r.report.seconds += std::chrono::duration<double>(Clock::now() - r.turn_start).count();
      r.report.status = r.outcome.status;
    }
  };

  const Running* winner = nullptr;
  for (int round = 0; winner == nullptr; ++round) {
    bool any = false;
    for (std::size_t i = 0; i < running.size() && winner == nullptr; ++i) {
      Running& r = running[i];
      if (r.finished) continue;
      if (in.guard.out_of_time()) break;
      any = true;
      const double seconds =
          std::min(r.stage->first_slice_seconds * std::pow(growth, round), std::max(0.0, in.guard.remaining()));
      turn(i, seconds);
      if (!r.finished) continue;
      if (r.error) break;
      if (r.outcome.status == Status::solved || (r.outcome.status == Status::unsolvable && r.outcome.complete))
        winner = &r;
    }
    if (!any || in.guard.out_of_time() ||
        std::any_of(running.begin(), running.end(), [](const Running& r) { return r.error != nullptr; }))
      break;
  }
  // Stop the stages still paused: resumed with `cancelled`, their next check reports time_limit and they end.
  for (std::size_t i = 0; i < running.size(); ++i) {
    Running& r = running[i];
    if (r.started && !r.finished) {
      r.cancelled = true;
      while (!r.finished) turn(i, 0);
    }
    if (r.thread.joinable()) r.thread.join();
  }
  for (const Running& r : running)
    if (r.error) std::rethrow_exception(r.error);
  Outcome result;
  result.status = Status::time_limit;
  const Running* pick = winner;
  if (pick == nullptr)
    for (const Running& r : running)
      if (r.finished && (pick == nullptr || failure_rank(r.outcome) < failure_rank(pick->outcome))) pick = &r;
  if (pick != nullptr) {
    result = pick->outcome;
    result.engine = pick->stage->name;
  }
  for (const Running& r : running)
    if (r.started) result.stages.push_back(r.report);
  // A stage stopped because the time ran out says time_limit, whatever its own outcome was.
  if (winner == nullptr && in.guard.out_of_time()) result.status = Status::time_limit;
  return result;
}

}  // namespace artiplan::search::detail
