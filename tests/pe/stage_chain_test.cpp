// A stage chain (models/pe/stage_chain.h) run in item order on one thread
// gives the times and statistics of one thread per stage, with a bursty
// source (the head starves), stages that drop items and a slow reader of
// the chain's output (the last stage is back-pressured), with and without
// temporal decoupling; and a later stage that asks about its input's
// timing is an error, as is a chain whose stages are not wired in a row.
#include <gtest/gtest.h>

#include "models/pe/stage_chain.h"
#include "sim/run.h"
#include "sim/stats.h"
#include "tests/support/isolated.h"
#include "tests/support/same_run.h"

using namespace edflow;
using nlohmann::json;
using sim::Tick;

namespace {

constexpr Tick kCycle = 10'000;

uint64_t mix(uint64_t x) {  // a fixed pseudo-random function of the item
  x ^= x >> 33; x *= 0xff51afd7ed558ccdULL; x ^= x >> 33;
  return x;
}

// Writes token i (e.index = i) at times[i].
class TokenSource : public sim::Pe {
 public:
  SC_HAS_PROCESS(TokenSource);
  TokenSource(const sc_core::sc_module_name& n, const sim::ClockDomain& clk, std::vector<Tick> times,
              pe::TokenFifo& out)
      : Pe(n, clk), times_(std::move(times)), out_(out) {
    SC_THREAD(run);
  }

 private:
  void run() {
    for (uint64_t i = 0; i < times_.size(); ++i) {
      start_item_at(times_[i]);
      pe::TokenRef t = pool_.make();
      t->e.index = i;
      emit(out_, std::move(t), 0);
      retire(0);
    }
    finish(out_);
  }
  std::vector<Tick> times_;
  pe::TokenFifo& out_;
  pe::TokenPool pool_;
};

// A stage whose II and latency are functions of the item; it drops every
// item with index % drop_mod == drop_rem (drop_mod 0: none).
class MixStage : public pe::Stage<pe::EdflowToken> {
 public:
  MixStage(const sc_core::sc_module_name& n, const sim::ClockDomain& clk, InFifo& in, OutFifo& out,
           uint64_t salt, uint64_t drop_mod = 0, uint64_t drop_rem = 0)
      : Stage(n, clk, in, out), salt_(salt), drop_mod_(drop_mod), drop_rem_(drop_rem) {}

 private:
  pe::Cost process(pe::EdflowToken& t, pe::EdflowToken&) override {
    const uint64_t i = t.e.index;
    const bool drop = drop_mod_ && i % drop_mod_ == drop_rem_;
    return {1 + mix(i + salt_) % 5, 1 + mix(i + salt_ + 1) % 9, !drop};
  }
  uint64_t salt_, drop_mod_, drop_rem_;
};

// A stage that asks its input's level (as DVSInterface's half-full check).
class LevelStage : public pe::Stage<pe::EdflowToken> {
 public:
  LevelStage(const sc_core::sc_module_name& n, const sim::ClockDomain& clk, InFifo& in, OutFifo& out)
      : Stage(n, clk, in, out) {}
  std::vector<size_t> levels;

 private:
  pe::Cost process(pe::EdflowToken&, pe::EdflowToken&) override {
    levels.push_back(input().level_at_reader(accepted_at()));
    return {1, 1};
  }
};

// Reads with a fixed II, recording each token's read time.
class TokenSink : public sim::Pe {
 public:
  SC_HAS_PROCESS(TokenSink);
  TokenSink(const sc_core::sc_module_name& n, const sim::ClockDomain& clk, pe::TokenFifo& in,
            uint64_t ii)
      : Pe(n, clk), in_(in), ii_(ii) {
    SC_THREAD(run);
  }
  std::vector<std::pair<uint64_t, Tick>> got;

 private:
  void run() {
    while (auto x = accept(in_)) {
      got.emplace_back((*x)->e.index, accepted_at());
      retire(ii_);
    }
    finish();
  }
  pe::TokenFifo& in_;
  uint64_t ii_;
};

pe::TokenFifo& fifo(std::vector<std::unique_ptr<pe::TokenFifo>>& all, const std::string& name,
                    size_t depth) {
  all.push_back(std::make_unique<pe::TokenFifo>("top." + name, depth, kCycle, kCycle));
  return *all.back();
}

// source -> [level (head), a, b (drops 1 in 4), c (drops 1 in 7)] -> sink
// (II 4: slower than the chain on average, so the chain's output fills).
json pipeline(Tick quantum, bool fuse) {
  sim::ClockDomain clk(100.0);
  std::vector<Tick> times;
  Tick t = 0;
  for (uint64_t i = 0; i < 20000; ++i) {
    t += (mix(i) % 9 == 0 ? 60 : mix(i) % 4) * kCycle;
    times.push_back(t);
  }
  std::vector<std::unique_ptr<pe::TokenFifo>> f;
  auto &f0 = fifo(f, "f0", 16), &f1 = fifo(f, "f1", 2), &f2 = fifo(f, "f2", 3), &f3 = fifo(f, "f3", 2),
       &f4 = fifo(f, "f4", 4);
  TokenSource src("src", clk, times, f0);
  LevelStage head("head", clk, f0, f1);
  MixStage a("a", clk, f1, f2, 10), b("b", clk, f2, f3, 20, 4, 1), c("c", clk, f3, f4, 30, 7, 2);
  TokenSink sink("sink", clk, f4, 4);
  f0.bind(src.local(), head.local());
  f1.bind(head.local(), a.local());
  f2.bind(a.local(), b.local());
  f3.bind(b.local(), c.local());
  f4.bind(c.local(), sink.local());
  std::unique_ptr<pe::StageChain> chain;
  if (fuse) chain = std::make_unique<pe::StageChain>(std::vector<pe::StageBase*>{&head, &a, &b, &c});
  const auto out = sim::run_to_completion(quantum);
  json j;
  j["deadlock"] = out.deadlock;
  j["end"] = out.end_time;
  j["stats"] = sim::StatRegistry::instance().to_json();
  j["got"] = sink.got;
  j["levels"] = head.levels;
  j["finished"] = head.finished() && a.finished() && b.finished() && c.finished();
  return j;
}

json run(Tick quantum, bool fuse) {
  auto r = test::run_isolated([=] { return pipeline(quantum, fuse); }, 120);
  EXPECT_TRUE(r.ok) << r.error;
  return r.value;
}

}  // namespace

TEST(StageChain, GivesTheTimesAndStatisticsOfOneThreadPerStage) {
  for (Tick q : {Tick{0}, Tick{100} * kCycle, Tick{1'000'000'000'000}}) {
    const json threads = run(q, false), fused = run(q, true);
    ASSERT_FALSE(threads["deadlock"].get<bool>());
    EXPECT_FALSE(fused["deadlock"].get<bool>()) << "quantum " << q;
    EXPECT_TRUE(fused["finished"].get<bool>()) << "quantum " << q;
    // Items were dropped, and the sink's input was full at times.
    EXPECT_LT(fused["got"].size(), 20000u);
    EXPECT_GT(fused["stats"]["c"]["backpressure_time"]["value"].get<uint64_t>(), 0u)
        << fused["stats"]["c"].dump();
    test::expect_same_run(threads, fused, {"got", "levels"}, "quantum " + std::to_string(q));
  }
}

TEST(StageChain, OnlyTheHeadMayAskAboutItsInputsTiming) {
  auto r = test::run_isolated([] {
    sim::ClockDomain clk(100.0);
    std::vector<std::unique_ptr<pe::TokenFifo>> f;
    auto &f0 = fifo(f, "f0", 4), &f1 = fifo(f, "f1", 2), &f2 = fifo(f, "f2", 2);
    TokenSource src("src", clk, {0, kCycle, 2 * kCycle}, f0);
    MixStage a("a", clk, f0, f1, 1);
    LevelStage late("late", clk, f1, f2);
    TokenSink sink("sink", clk, f2, 1);
    f0.bind(src.local(), a.local());
    f1.bind(a.local(), late.local());
    f2.bind(late.local(), sink.local());
    pe::StageChain chain({&a, &late});
    sim::run_to_completion(0);
    return json{};
  }, 60);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("late asks the level of its input FIFO but is not the head"),
            std::string::npos) << r.error;
}

TEST(StageChain, StagesMustReadWhatThePreviousOneWrites) {
  auto r = test::run_isolated([] {
    sim::ClockDomain clk(100.0);
    std::vector<std::unique_ptr<pe::TokenFifo>> f;
    auto &f0 = fifo(f, "f0", 4), &f1 = fifo(f, "f1", 2), &f2 = fifo(f, "f2", 2), &f3 = fifo(f, "f3", 2);
    MixStage a("a", clk, f0, f1, 1), b("b", clk, f2, f3, 2);
    try {
      pe::StageChain chain({&a, &b});
    } catch (const std::invalid_argument& e) {
      return json{{"error", e.what()}};
    }
    return json{{"error", ""}};
  }, 60);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.value["error"], "b reads top.f2, not what a writes (top.f1)");
}
