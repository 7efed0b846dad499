// A chain of Stages run in item order on one SystemC thread (the head's):
// take item n from the chain's input FIFO into the head, then let each
// later stage accept and do the one item now in its input FIFO, until a
// stage drops it (Cost.emit = false) or the last one writes it out.
//
// Why this is exact: every time a Stage computes comes from the FIFO
// formulas (sim/timed_fifo.h: w_n = max(t, r_{n-D} + free, w_{n-1}),
// r_n = max(t_r, w_n + lat, r_{n-1})) and its own local clock, never from
// the order in which the kernel runs processes; a FIFO only blocks a
// process until the item or slot it needs exists in simulation order. In
// item order an inner FIFO holds at most the one item in flight: item n is
// written when item n-1 was already read downstream, so an inner write
// never waits for room and an inner read never waits for an item. What
// the kernel did per hop (a blocking wait, a notify, a thread switch) is
// gone; the times, and so every statistic, are the same. Only the chain's
// ends still block: the head reading the chain's input, the last stage
// writing the chain's output.
//
// The rule that makes it so: a stage whose work asks a time-dependent
// question (the level of its input FIFO at t, a TimedRegister another
// process writes) must be the head of its chain. Answering it may need
// the stages before it to have run ahead, which they cannot while the
// chain's one thread waits inside it. Stage::input() enforces this for
// the input level; EdflowIp (platforms/davis346zynq/edflow/edflow_ip.cpp) starts
// a chain at each stage that reads a config register.
//
// The rule is needed, not enough: a chain holds fewer items in flight than
// its stages on their own threads (one per inner FIFO's depth), since only
// its ends block. A process that waits for a chain stage's horizon while,
// by another path, the chain waits for it can then stall where the
// threads would not: EdflowIp keeps SFAST on its threads when the PS polls
// SFAST's status and DVSInterface, behind SFAST, waits for the PS.
//
// Between items every stage is, as a stage on its own thread blocked in
// take() would be, waiting for its input: its horizon keeps the lookahead
// through that FIFO (its next item cannot be read before it arrives), so
// readers of the chain's output and of its status registers see the same
// promises as before. While it works on an item its horizon is its own
// time, as always.
#pragma once
#include <vector>

#include "models/pe/stage.h"

namespace edflow::pe {

class StageChain {
 public:
  // stages[k] must read what stages[k-1] writes; stages[0] is the head,
  // whose SC_THREAD runs them all.
  explicit StageChain(std::vector<StageBase*> stages);
  StageChain(const StageChain&) = delete;
  StageChain& operator=(const StageChain&) = delete;

  const std::vector<StageBase*>& stages() const { return stages_; }
  // The head's thread: until the end of the stream, then each later stage
  // finds its input closed and empty, finishes and closes its output.
  void run();

 private:
  std::vector<StageBase*> stages_;
};

}  // namespace edflow::pe
