// A PE that turns one input item into at most one output item: the shape
// of every EDFLOW PE. The derived PE says what one item costs (II and
// latency in cycles, data dependent) and does its part of the function.
#pragma once
#include <type_traits>
#include <utility>

#include "models/pe/edflow_token.h"
#include "models/pe/item_service.h"
#include "models/pe/stage_cost.h"
#include "sim/pe.h"
#include "sim/trace_hub.h"

namespace edflow::pe {

class StageChain;

// What a stream of In carries (edflow_token.h): an event token by handle,
// a column-stream item as itself (it holds handles).
template <class T> struct StreamItem { using type = T; };
template <> struct StreamItem<EdflowToken> { using type = TokenRef; };
template <class T> using StreamOf = sim::TimedFifo<typename StreamItem<T>::type>;

inline EdflowToken& item_of(TokenRef& r) { return *r; }
inline PatchToken& item_of(PatchToken& p) { return p; }

// What a StageChain (stage_chain.h) drives of a Stage, whatever its item
// types. Its thread runs the stage on its own (the simple path), runs the
// whole chain when the stage is a chain's head, and ends at once when the
// stage is a later member of a chain (the head's thread runs it).
class StageBase : public sim::Pe {
 public:
  SC_HAS_PROCESS(StageBase);
  StageBase(const sc_core::sc_module_name& name, const sim::ClockDomain& clk);

  // The FIFOs it reads and writes, for wiring checks.
  virtual const sim::FifoBase& input_fifo() const = 0;
  virtual const sim::FifoBase& output_fifo() const = 0;

 protected:
  friend class StageChain;
  // Takes the next input item (blocking) and does it; at the end of the
  // stream finishes (closes the output) and returns false.
  virtual bool advance() = 0;
  // One step of its chain (StageChain::run): the head takes the chain's
  // next item (false at the end of the stream), a later stage does the
  // item in its input FIFO if there is one (false: there is none, the item
  // left the stream before it). One virtual call per stage and item: the
  // input check, the advance and the horizon's FIFO are the Stage's own.
  virtual bool chain_step() = 0;
  bool chain_head() const { return chain_head_; }
  // A question about the input's timing (its level at t) needs the stages
  // before this one to run ahead of it: only a chain's head may ask it.
  void require_chain_head(const char* question) const;

 private:
  void run();
  StageChain* chain_ = nullptr;  // set while the platform is built
  bool chain_head_ = false;
};

template <class In, class Out = In>
class Stage : public StageBase {
 public:
  using InFifo = StreamOf<In>;
  using OutFifo = StreamOf<Out>;
  Stage(const sc_core::sc_module_name& name, const sim::ClockDomain& clk, InFifo& in, OutFifo& out)
      : StageBase(name, clk), in_(in), out_(out),
        work_(stat_group().counter("work_time", "ps",
                                   "time the PE's own work took (its cycle formula), without waiting "
                                   "for streamed input or output room")),
        service_(stat_group(), static_cast<double>(clk.period())) {}

  const sim::FifoBase& input_fifo() const override { return in_; }
  const sim::FifoBase& output_fifo() const override { return out_; }

 protected:
  // Does the PE's work on `in`, writing its result into `out`. The token is
  // the same pooled record on both sides: a PE that changes the item's type
  // only adds (RWSlices) or drops (ColSad) the pixel patch.
  virtual Cost process(In& in, Out& out) = 0;
  // The input stream, for questions about its timing (DvsInterface's
  // half-full check): such a stage must head its chain.
  InFifo& input() {
    require_chain_head("the level of its input FIFO");
    return in_;
  }

 private:
  bool advance() override {
    auto x = accept(in_);
    if (!x) {
      finish(out_);
      return false;
    }
    // Everything the stage does for the item happens at or after it was
    // accepted: saying so lets a process waiting for its horizon (the
    // firmware reading a status register) go on while the stage itself
    // waits in the item's work (for a config register the firmware writes).
    local().advance_to(accepted_at());
    if constexpr (std::is_same_v<In, Out>) {  // work in place
      step(item_of(*x), item_of(*x), *x);
    } else if constexpr (std::is_same_v<In, EdflowToken> && std::is_same_v<Out, PatchToken>) {
      PatchToken o{std::move(*x), {}};  // the token gains a patch
      step(*o.t, o, o);
    } else {
      static_assert(std::is_same_v<In, PatchToken> && std::is_same_v<Out, EdflowToken>);
      step(*x, *x->t, x->t);  // the token goes on; its patch back to the pool with *x
    }
    return true;
  }
  // The horizon while it works is its own time (it may still write before
  // its input's next arrival), and its input's next arrival again once it
  // is done: its next act is that read, whether the thread is still busy
  // with later stages (the head) or not yet back to it (a later stage).
  // The head needs this as much as the others: the firmware polling its
  // status register (sfast.events_in) waits for its horizon while the
  // thread runs the rest of the chain, and the head, once it takes its
  // next item, may wait for the firmware in turn (sfast.config).
  bool chain_step() override {
    if (!chain_head() && !has_input()) return false;
    local().set_awaiting(nullptr);
    const bool more = Stage::advance();  // not virtual: inlined here
    local().set_awaiting(&in_);
    return more;
  }
  // An item is in the input FIFO, unread.
  bool has_input() const { return in_.pushed() > in_.popped(); }

  // A column-streaming input is done one cycle after its last column came;
  // a streaming output hands the end time on, a whole output waits for it.
  // `item` is what goes into the output FIFO, the handle of `o`; an item
  // that leaves the stream is given back with it.
  void step(In& x, Out& o, typename StreamItem<Out>::type& item) {
    const sim::Tick upstream_end = stream_end(x);
    const Cost c = process(x, o);
    count(work_, cycles(c.ii));
    const ItemKind kind = kind_of(x);
    service_.sample(kind, c.ii);
    const bool tracing = sim::TraceHub::on();
    const uint64_t index = tracing ? event_of(x).index : 0;  // x may move on in emit
    sim::Tick end = accepted_at() + cycles(c.ii);
    uint64_t busy = c.ii;
    if (upstream_end && upstream_end + cycles(1) > end) {
      end = upstream_end + cycles(1);
      busy = (end - accepted_at()) / period();  // only here: a divide per hop was ~1 % of a run
    }
    sim::Tick stall = 0;
    if (c.emit) {
      stream_end(o) = c.streaming ? end : 0;
      const uint64_t latency = c.streaming ? c.latency : std::max(c.latency, busy);
      stall = emit(out_, std::move(item), latency) - accepted_at() - cycles(latency);
      // The last column leaves at `end`, later by what held the first one.
      if (c.streaming) service_.sample_stream_end(end - accepted_at() + stall);
    }
    if (tracing) [[unlikely]] trace_item(kind, busy, stall, index);
    retire(busy);
  }

  [[gnu::noinline]] void trace_item(ItemKind kind, uint64_t busy, sim::Tick stall, uint64_t index) {
    sim::TraceHub::instance().item(*this, accepted_at(), accepted_at() + cycles(busy), stall,
                                   kItemKindNames[static_cast<size_t>(kind)], index);
  }

  InFifo& in_;
  OutFifo& out_;
  sim::Counter& work_;
  ItemService service_;
};

}  // namespace edflow::pe
