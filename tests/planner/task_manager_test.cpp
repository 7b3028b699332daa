// The task manager's scheduling: parallel on different resources, interruption
// on a conflict, queuing with "then", and stopping.
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "vh/planner/task_manager.h"

namespace vh::planner {
namespace {

// A task that runs for a fixed number of ticks and records what happened to it.
class TickTask : public Task {
 public:
  TickTask(std::string name, par::Resources r, int ticks, std::vector<std::string>* log)
      : Task(std::move(name), r), ticks_(ticks), log_(log) {}
  void start(TaskContext&) override { log_->push_back("start " + name()); }
  TaskStatus step(TaskContext&) override {
    return --ticks_ <= 0 ? TaskStatus::Done : TaskStatus::Running;
  }
  void finish(TaskContext&, TaskStatus how) override {
    log_->push_back(std::string(to_string(how)) + " " + name());
  }

 private:
  int ticks_;
  std::vector<std::string>* log_;
};

struct TaskManagerTest : ::testing::Test {
  world::World world;
  AgentBody body{"ava", 1.7f};
  std::vector<SpokenLine> says;
  std::vector<std::string> log;
  Intent intent;
  TaskManager tm;
  TaskContext ctx{body, world, 0.0, 1.0f / 60, says, intent, nullptr, {}, nullptr, 0};

  std::vector<std::unique_ptr<Task>> chain(std::initializer_list<std::tuple<const char*, par::Resources, int>> steps) {
    std::vector<std::unique_ptr<Task>> out;
    for (auto [n, r, t] : steps) out.push_back(std::make_unique<TickTask>(n, r, t, &log));
    return out;
  }
  void run(int ticks) {
    for (int i = 0; i < ticks; ++i) tm.step(ctx);
  }
};

TEST_F(TaskManagerTest, EmptyChainIsIgnored) {
  tm.submit({}, false);
  EXPECT_TRUE(tm.idle());
}

TEST_F(TaskManagerTest, DifferentResourcesRunInParallel) {
  tm.submit(chain({{"walk", par::kLegs, 10}}), false);
  tm.submit(chain({{"watch", par::kNoResource, 10}}), false);
  tm.step(ctx);
  EXPECT_EQ(tm.running(), (std::vector<std::string>{"walk", "watch"}));
}

TEST_F(TaskManagerTest, ConflictingInstructionInterrupts) {
  tm.submit(chain({{"walk", par::kLegs, 100}, {"sit", par::kLegs, 5}}), false);
  run(3);
  tm.submit(chain({{"run", par::kLegs, 5}}), false);
  tm.step(ctx);
  EXPECT_EQ(tm.running(), std::vector<std::string>{"run"});
  EXPECT_EQ(log, (std::vector<std::string>{"start walk", "interrupted walk", "start run"}));
  auto events = tm.take_events();
  int interrupted = 0;
  for (auto& e : events) interrupted += e.status == TaskStatus::Interrupted;
  EXPECT_EQ(interrupted, 2);  // walk, and the sit that was to follow it
}

TEST_F(TaskManagerTest, QueuedChainWaitsForEarlierOnes) {
  tm.submit(chain({{"look", par::kNoResource, 5}}), false);
  tm.submit(chain({{"walk", par::kLegs, 3}}), true);
  run(3);
  EXPECT_EQ(tm.running(), std::vector<std::string>{"look"});
  run(10);
  EXPECT_EQ(log, (std::vector<std::string>{"start look", "done look", "start walk", "done walk"}));
  EXPECT_TRUE(tm.idle());
}

TEST_F(TaskManagerTest, ChainStepsRunInSequence) {
  tm.submit(chain({{"walk", par::kLegs, 2}, {"reach", par::kRightArm, 2}}), false);
  run(10);
  EXPECT_EQ(log, (std::vector<std::string>{"start walk", "done walk", "start reach", "done reach"}));
}

TEST_F(TaskManagerTest, EitherArmTakesTheFreeArm) {
  tm.submit(chain({{"carry", par::kLeftArm, 50}}), false);
  tm.submit(chain({{"wave", par::kEitherArm, 50}}), false);
  tm.step(ctx);
  EXPECT_EQ(tm.running().size(), 2u);
  tm.submit(chain({{"point", par::kEitherArm, 50}}), true);
  tm.step(ctx);
  EXPECT_EQ(tm.running().size(), 2u);  // no third arm
}

TEST_F(TaskManagerTest, StopByPredicate) {
  tm.submit(chain({{"walk", par::kLegs, 100}}), false);
  tm.submit(chain({{"watch", par::kNoResource, 100}}), false);
  tm.step(ctx);
  tm.stop(ctx, [](const Task& t) { return t.name() == "walk"; }, "told to stop");
  EXPECT_EQ(tm.running(), std::vector<std::string>{"watch"});
  tm.stop(ctx, [](const Task&) { return true; }, "told to stop");
  EXPECT_TRUE(tm.idle());
}

}  // namespace
}  // namespace vh::planner
