#include "vh/planner/task_manager.h"

#include <algorithm>

#include "posture_tasks.h"

namespace vh::planner {
namespace {

int arms_in(par::Resources r) {
  return ((r & par::kLeftArm) ? 1 : 0) + ((r & par::kRightArm) ? 1 : 0) +
         ((r & par::kEitherArm) ? 1 : 0);
}

// Whether a task wanting `want` can run beside tasks holding `busy`. kEitherArm
// stands for one arm, whichever is free, so arms conflict only when more than
// two would be needed.
bool conflicts(par::Resources busy, par::Resources want) {
  constexpr par::Resources kExclusive = par::kLegs | par::kLeftArm | par::kRightArm | par::kVoice;
  if ((busy & want & kExclusive) != 0) return true;
  return arms_in(want) > 0 && arms_in(busy) + arms_in(want) > 2;
}

}  // namespace

const char* to_string(TaskStatus s) {
  switch (s) {
    case TaskStatus::Queued: return "queued";
    case TaskStatus::Started: return "started";
    case TaskStatus::Running: return "running";
    case TaskStatus::Done: return "done";
    case TaskStatus::Failed: return "failed";
    case TaskStatus::Interrupted: return "interrupted";
  }
  return "queued";
}

void TaskManager::submit(std::vector<std::unique_ptr<Task>> chain, bool queued) {
  if (chain.empty()) return;
  Chain c;
  c.queued = queued;
  c.serial = next_serial_++;
  c.waits_for = queued ? c.serial : 0;
  for (auto& t : chain) {
    int id = next_id_++;
    events_.push_back({id, t->name(), t->object(), TaskStatus::Queued, ""});
    c.steps.push_back(Slot{id, std::move(t)});
  }
  chains_.push_back(std::move(c));
}

bool TaskManager::blocked(const Chain& chain) const {
  if (chain.waits_for == 0) return false;
  return std::any_of(chains_.begin(), chains_.end(),
                     [&](const Chain& c) { return c.serial < chain.waits_for; });
}

void TaskManager::finish_front(Chain& chain, TaskContext& ctx, TaskStatus how,
                               const std::string& reason) {
  Slot& s = chain.steps.front();
  if (chain.running) s.task->finish(ctx, how);
  std::string why = reason.empty() ? s.task->reason() : reason;
  events_.push_back({s.id, s.task->name(), s.task->object(), how, why,
                     how == TaskStatus::Done && s.task->announce()});
  chain.steps.erase(chain.steps.begin());
  chain.running = false;
}

void TaskManager::stop(TaskContext& ctx, const std::function<bool(const Task&)>& which,
                       const std::string& reason) {
  for (Chain& c : chains_) {
    bool hit = std::any_of(c.steps.begin(), c.steps.end(),
                           [&](const Slot& s) { return which(*s.task); });
    if (!hit) continue;
    while (!c.steps.empty()) finish_front(c, ctx, TaskStatus::Interrupted, reason);
  }
  std::erase_if(chains_, [](const Chain& c) { return c.steps.empty(); });
}

void TaskManager::step(TaskContext& ctx) {
  // Start what can start, in submission order. A fresh, unqueued chain takes the
  // resources it needs from older chains; anything else waits for them.
  for (std::size_t i = 0; i < chains_.size(); ++i) {
    Chain& c = chains_[i];
    if (c.running || c.steps.empty() || blocked(c)) continue;
    par::Resources want = c.steps.front().task->resources();
    bool fresh = !c.queued;
    par::Resources busy = 0;
    for (std::size_t j = 0; j < chains_.size(); ++j)
      if (j != i && chains_[j].running) busy |= chains_[j].steps.front().task->resources();
    if (conflicts(busy, want)) {
      if (!fresh) continue;
      for (std::size_t j = 0; j < chains_.size(); ++j) {
        Chain& other = chains_[j];
        if (j == i || !other.running || other.serial > c.serial) continue;
        if (!conflicts(other.steps.front().task->resources(), want)) continue;
        while (!other.steps.empty())
          finish_front(other, ctx, TaskStatus::Interrupted, "interrupted by a new instruction");
      }
      busy = 0;
      for (std::size_t j = 0; j < chains_.size(); ++j)
        if (j != i && chains_[j].running) busy |= chains_[j].steps.front().task->resources();
      if (conflicts(busy, want)) continue;
    }
    // A seated body stands up before its legs go anywhere: the Actionary's
    // "standing", checked again as the step starts (a walk planned with a sit
    // before it in the same instruction).
    if (ctx.agent.seated() && c.steps.front().task->needs_standing()) {
      const int id = next_id_++;
      events_.push_back({id, "stand_up", "", TaskStatus::Queued, ""});
      c.steps.insert(c.steps.begin(), Slot{id, std::make_unique<StandTask>(ctx.agent.effort)});
    }
    c.running = true;
    Slot& s = c.steps.front();
    events_.push_back({s.id, s.task->name(), s.task->object(), TaskStatus::Started, ""});
    s.task->start(ctx);
  }

  for (Chain& c : chains_) {
    if (!c.running) continue;
    TaskStatus st = c.steps.front().task->step(ctx);
    if (st == TaskStatus::Done) {
      finish_front(c, ctx, TaskStatus::Done, "");
      // A chain that has begun is no longer fresh: later steps wait politely.
      c.waits_for = 0;
      c.queued = true;
    } else if (st == TaskStatus::Failed) {
      std::string why = c.steps.front().task->reason();
      finish_front(c, ctx, TaskStatus::Failed, why);
      while (!c.steps.empty())
        finish_front(c, ctx, TaskStatus::Interrupted, "an earlier step failed");
    }
  }
  std::erase_if(chains_, [](const Chain& c) { return c.steps.empty(); });
}

std::vector<std::string> TaskManager::running() const {
  std::vector<std::string> out;
  for (const Chain& c : chains_)
    if (c.running) out.push_back(c.steps.front().task->name());
  return out;
}

std::vector<TaskEvent> TaskManager::take_events() {
  std::vector<TaskEvent> out;
  out.swap(events_);
  return out;
}

}  // namespace vh::planner
