#include "retime/chain_retimer.h"

#include <fmt/format.h>

#include <algorithm>
#include <deque>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "models/pe/abmof_cost.h"
#include "models/pe/sfast_cost.h"
#include "retime/back_end.h"
#include "retime/work_block.h"
#include "sim/kind_histogram.h"

namespace edflow::retime {

using nlohmann::json;
using pe::Cost;
using sim::Tick;

namespace {

// The EDFLOW PEs in the order of the platform's chain (edflow_ip.cpp).
enum class Kind : uint8_t {
  pre, rw_sae, ranker, detector, check, combine, dvs, rotator,
  rw_slices, reorder, col_sad, row_sum, find_min, init_offset, density
};

struct Link {
  Kind kind;
  int scale;
  std::string in;  // its input FIFO, below top.edflow
};

// EdflowIp's build_sfast, build_abmof and build_abmof_scale, as links.
std::vector<Link> layout(const ChainParams& p) {
  std::vector<Link> l = {{Kind::pre, 0, "ip_input"},
                         {Kind::rw_sae, 0, "sfast.pre_to_rw"},
                         {Kind::ranker, 0, "sfast.rw_to_rank"},
                         {Kind::detector, 0, "sfast.rank_to_detect"},
                         {Kind::check, 0, "sfast.detect_to_check"},
                         {Kind::combine, 0, "sfast.check_to_combine"},
                         {Kind::dvs, 0, "abmof_input"},
                         {Kind::rotator, 0, "abmof.select"}};
  std::string next = "abmof.rotated";
  for (int s = p.scales - 1; s >= 0; --s) {
    const std::string sc = "abmof.s" + std::to_string(s) + ".";
    l.push_back({Kind::rw_slices, s, next});
    std::string to_sad = sc + "columns";
    if (s < 2 && p.reorder) {
      l.push_back({Kind::reorder, s, to_sad});
      to_sad = sc + "reordered";
    }
    l.push_back({Kind::col_sad, s, to_sad});
    l.push_back({Kind::row_sum, s, sc + "col_sums"});
    l.push_back({Kind::find_min, s, sc + "block_sads"});
    next = sc + "of_ret";
    if (s > 0) {
      l.push_back({Kind::init_offset, s, next});
      next = sc + "offset";
    }
  }
  l.push_back({Kind::density, 0, next});
  return l;
}

int depth_of(const ChainParams& p, const std::string& fifo) {
  if (fifo == "ip_input") return p.fifo.ip_input;
  if (fifo.rfind("sfast.", 0) == 0) return p.fifo.sfast_stream;
  if (fifo == "abmof_input") return p.fifo.abmof_input;
  const bool column = fifo.find(".columns") != std::string::npos || fifo.find(".reordered") != std::string::npos;
  return column ? p.fifo.abmof_column : p.fifo.abmof_event;
}

// The kind the PE's statistics count the item as (kind_from on the token
// as the PE leaves it: SFAST knows no corner before finalCornerChecking,
// ABMOF's rotation is known from SliceRotator on).
pe::ItemKind kind_at(Kind k, const IpWork& ip) {
  switch (k) {
    case Kind::pre: case Kind::rw_sae: case Kind::ranker: case Kind::detector:
      return pe::kind_from(ip.pre_rotated, false, false);
    case Kind::check: return pe::kind_from(ip.pre_rotated, false, ip.corner_checked);
    case Kind::combine: return pe::kind_from(ip.pre_rotated, false, ip.corner);
    case Kind::dvs: return pe::kind_from(ip.pre_rotated, ip.matched, ip.corner);
    default: return pe::kind_from(ip.pre_rotated || ip.rotated, ip.matched, ip.corner);
  }
}

struct Stage {
  Stage(Kind k, int s, double period, const std::string& n)
      : kind(k), scale(s), name(n), pe(period),
        service(std::vector<std::string>(pe::kItemKindNames.begin(), pe::kItemKindNames.end())),
        stream_end(period) {}
  Kind kind;
  int scale;
  std::string name;
  RetimedPe pe;
  sim::KindHistogram service;  // ItemService's service_cycles
  sim::Distribution stream_end;  // and latency_stream_end
  // Stage's work_time: the period times the service cycles' sum (read
  // from the histogram at the end, not added per item).
  Tick work(Tick period) const {
    Tick w = 0;
    for (const auto& [ii, n] : service.histogram(sim::KindHistogram::kAll)) w += period * ii * n;
    return w;
  }
};

using Fifo = RetimedFifo<sim::TimesOnly>;

class Chain {
 public:
  Chain(const WorkTrace& t, const ChainParams& p, const BackEndParams& back, FrontEnd& front)
      : t_(t), p_(p), front_(front), period_(back.pl_period()), back_(t, back) {
    const json& fifos = t.footer().at("fifos");
    for (const Link& l : layout(p)) {
      const std::string in = std::string(kIp) + l.in;
      if (!fifos.contains(in)) throw std::runtime_error("work trace " + t.path() + ": no FIFO " + in + " in its run");
      fifos_.push_back(std::make_unique<Fifo>(static_cast<size_t>(depth_of(p, l.in)), period_, period_));
      fifo_names_.push_back(in);
      stages_.push_back(std::make_unique<Stage>(l.kind, l.scale, static_cast<double>(period_),
                                                fifos.at(in).at("reader").get<std::string>()));
    }
    while (stages_[split_]->kind != Kind::dvs) ++split_;
    skip_ = p.abmof.skip_when_half_full;
  }

  // The trace's next event (in order); false at a change.
  bool event(const WorkItem& it);
  // The trace is over: the events still ahead of ABMOF; false at a change.
  bool finish();
  uint64_t events() const { return pushed_; }
  json report();

  // The multi-lane pass (retime_chain_many): event by event as event()
  // without the half-full skip, each stage's cost given by the lane's
  // group (equal cost parameters, cost_at of its first lane).
  size_t stage_count() const { return stages_.size(); }
  // The next event into the IP input; false at a change.
  bool begin_event(const WorkItem& it) {
    current_ = pushed_++;
    upstream_end_ = 0;
    return feed(current_, it);
  }
  std::optional<Cost> cost_at(size_t k, const IpWork& ip) const { return cost(*stages_[k], ip); }
  // Stage k on the current event at cost c (the lane's service histogram is its group's).
  void step_at(size_t k, const WorkItem& it, const Cost& c) {
    Stage& s = *stages_[k];
    time(k, s, it, accept(k, s), c, upstream_end_);
  }
  bool no_schedule(size_t k, const WorkItem& it) { return unscheduled(it, current_, *stages_[k]); }
  // The service histograms counted once for the lane's group.
  void take_service(const std::vector<sim::KindHistogram>& h) {
    for (size_t k = 0; k < stages_.size(); ++k) stages_[k]->service = h[k];
  }
  const sim::KindHistogram& service(size_t k) const { return stages_[k]->service; }
  pe::ItemKind kind(size_t k, const IpWork& ip) const { return kind_at(stages_[k]->kind, ip); }
  const std::optional<Change>& changed() const { return changed_ ? changed_ : back_.changed(); }

 private:
  static constexpr const char* kIp = "top.edflow.";
  bool feed(uint64_t i, const WorkItem& it);
  // Stages [from, to) on event i; the last writes into the back end.
  bool steps(uint64_t i, const WorkItem& it, size_t from, size_t to);
  // Runs SFAST on the events ahead as far as ABMOF's input has room, and
  // ABMOF on those whose half-full decision is known.
  bool advance(bool trace_over);
  bool skip_known(bool trace_over) const;
  // Stage k takes its next item (Pe::begin_item): its read time.
  Tick accept(size_t k, Stage& s) {
    const Tick r = fifos_[k]->read(s.pe.ready());
    s.pe.begin(r);
    return r;
  }
  // Stage k's item read at r, costing c: its end, its output's write, its retire.
  // Inlined into both drivers (steps and step_at), as the loop's body was before there were two.
  [[gnu::always_inline]] void time(size_t k, Stage& s, const WorkItem& it, Tick r, const Cost& c, Tick& upstream_end);
  bool unscheduled(const WorkItem& it, uint64_t i, const Stage& s) {
    return change(it, i, s.name, "more slice words to clear than its closed-form schedule covers (RWSlices' "
                                 "per-access schedule, not re-timed)");
  }
  // Inlined into both callers (steps and cost_at): out of line it was ~8 % of the single pass.
  [[gnu::always_inline]] std::optional<Cost> cost(const Stage& s, const IpWork& ip) const;
  bool change(const WorkItem& it, uint64_t i, const std::string& place, const std::string& why) {
    changed_ = Change{it.index, i, place, why};
    return false;
  }

  const WorkTrace& t_;
  const ChainParams& p_;
  FrontEnd& front_;  // times the IP input's writes
  Tick period_;
  BackEnd back_;
  std::vector<std::unique_ptr<Fifo>> fifos_;  // fifos_[k] is stage k's input
  std::vector<std::string> fifo_names_;
  std::vector<std::unique_ptr<Stage>> stages_;
  std::optional<Change> changed_;
  // DVSInterface's place in the chain, whether it skips when half full,
  // and the events SFAST ran ahead of it: ahead_[k] is event
  // back_done_ + k, the first front_done_ - back_done_ of them through SFAST.
  size_t split_ = 0;
  bool skip_ = false;
  std::deque<WorkItem> ahead_;
  uint64_t pushed_ = 0, front_done_ = 0, back_done_ = 0;
  // The multi-lane pass's event and its column-streaming end so far.
  uint64_t current_ = 0;
  Tick upstream_end_ = 0;
};

// The front end (front_end_retimer.h) times event i's write into the IP
// input FIFO, the DAVIS controller's pauses for its full flag included.
bool Chain::feed(uint64_t i, const WorkItem& it) {
  if (front_.event(it, *fifos_[0])) return true;
  changed_ = front_.changed();
  changed_->ip_output = i;
  return false;
}

inline std::optional<Cost> Chain::cost(const Stage& s, const IpWork& ip) const {
  namespace c = pe::cost;
  const int r = p_.abmof.radius;
  const auto iterations = [&] {
    return ip.matched ? c::sad_iterations(r, p_.block[static_cast<size_t>(s.scale)], p_.npc[static_cast<size_t>(s.scale)]) : 0;
  };
  switch (s.kind) {
    case Kind::pre: return c::sfast_pre_process(p_.sfast, ip.pre_rotated);
    case Kind::rw_sae: return c::sfast_rw_sae(p_.sfast);
    case Kind::ranker: return c::streak_ranker(p_.sfast, ip.ring);
    case Kind::detector: return c::streak_detector(p_.sfast, ip.ring);
    case Kind::check: return c::final_corner_checking(p_.sfast);
    case Kind::combine: return c::sfast_output_combine(p_.sfast, true);
    case Kind::dvs: return c::dvs_interface();
    case Kind::rotator: return c::slice_rotator(p_.abmof, ip.rotated);
    case Kind::rw_slices: {
      const uint64_t steps = ip.matched ? static_cast<uint64_t>(p_.block[static_cast<size_t>(s.scale)] + 2 * r) : 1;
      const uint64_t clears = ip.clears[static_cast<size_t>(s.scale)];
      if (clears > 2 * steps) return std::nullopt;  // RwSlices::per_access's queueing
      return c::rw_slices(p_.abmof, s.scale, ip.matched, c::rw_slices_schedule(steps, clears, ip.matched, p_.ports));
    }
    case Kind::reorder: return c::reorder_stream(p_.abmof, s.scale, ip.matched, iterations());
    case Kind::col_sad: return c::col_sad(p_.abmof, s.scale, ip.matched, iterations());
    case Kind::row_sum: return c::row_summer(p_.abmof, s.scale, ip.matched, iterations());
    case Kind::find_min: return c::find_stream_min(p_.abmof, ip.matched);
    case Kind::init_offset: return c::get_init_offset();
    case Kind::density: return c::density_check_and_feedback(p_.abmof, ip.rotated);
  }
  return std::nullopt;
}

// Without the half-full skip, event by event through every stage. With
// it, DVSInterface's decision for event n reads how many later events
// SFAST wrote into ABMOF's input by n's accept (TimedFifo::level_at_reader):
// SFAST runs ahead (its writes need only the reads of D events back).
bool Chain::event(const WorkItem& it) {
  const uint64_t i = pushed_++;
  if (!skip_) return feed(i, it) && steps(i, it, 0, stages_.size());
  ahead_.push_back(it);
  return advance(false);
}

bool Chain::finish() {
  if (skip_ && !advance(true)) return false;
  front_.last_pause(*fifos_[0]);
  if (!front_.finish()) {
    changed_ = front_.changed();
    changed_->ip_output = pushed_;
    return false;
  }
  back_.finish();
  return true;
}

// Known once SFAST wrote an event after n's accept, or as many as fit
// in the FIFO (the next needs n's own read), or there are no more.
bool Chain::skip_known(bool trace_over) const {
  const Fifo& in = *fifos_[split_];
  if (front_done_ == back_done_) return false;
  if (trace_over && front_done_ == pushed_) return true;
  if (front_done_ - back_done_ >= in.q.depth()) return true;
  const Tick a = in.q.read_time(stages_[split_]->pe.ready());
  return in.q.slot(front_done_ - 1).written > a;
}

bool Chain::advance(bool trace_over) {
  const uint64_t depth = fifos_[split_]->q.depth();
  for (;;) {
    while (front_done_ < pushed_ && front_done_ < back_done_ + depth) {
      const WorkItem& it = ahead_[front_done_ - back_done_];
      if (!feed(front_done_, it) || !steps(front_done_, it, 0, split_)) return false;
      ++front_done_;
    }
    if (!skip_known(trace_over)) return true;
    if (!steps(back_done_, ahead_.front(), split_, stages_.size())) return false;
    ahead_.pop_front();
    ++back_done_;
  }
}

// Stages [from, to) on event i (Stage::step), the last into the back end.
bool Chain::steps(uint64_t i, const WorkItem& it, size_t from, size_t to) {
  Tick upstream_end = 0;  // the token's stream_end (none enters SFAST or ABMOF)
  for (size_t k = from; k < to; ++k) {
    Stage& s = *stages_[k];
    const Tick r = accept(k, s);
    if (k == split_ && skip_ && (it.ip.matched || it.ip.skipped)) {
      // This event plus those still waiting behind it (DvsInterface::process).
      const size_t level = fifos_[k]->q.count_written_by(r) + 1;
      if ((2 * level >= fifos_[k]->q.depth()) != it.ip.skipped)
        return change(it, i, s.name, it.ip.skipped ? "the half-full skip of the recorded run would not happen"
                                                   : "a half-full skip the recorded run did not have");
    }
    const std::optional<Cost> c = cost(s, it.ip);
    if (!c) return unscheduled(it, i, s);
    s.service.add(static_cast<size_t>(kind_at(s.kind, it.ip)), c->ii);
    time(k, s, it, r, *c, upstream_end);
  }
  return true;
}

inline void Chain::time(size_t k, Stage& s, const WorkItem& it, Tick r, const Cost& c, Tick& upstream_end) {
  const Tick P = period_;
  Tick end = r + P * c.ii;
  uint64_t busy = c.ii;
  if (upstream_end && upstream_end + P > end) {
    end = upstream_end + P;
    busy = (end - r) / P;
  }
  upstream_end = c.streaming ? end : 0;
  const uint64_t latency = c.streaming ? c.latency : std::max(c.latency, busy);
  const Tick want = s.pe.want(P * latency);
  const Tick w = k + 1 < stages_.size() ? fifos_[k + 1]->write_blocking(want) : back_.event_from_chain(it, want);
  s.pe.emitted(want, w);
  if (c.streaming) s.stream_end.sample(end - r + (w - want));
  s.pe.retire(P * busy);
}

json stat_json(const sim::Stat& s) {
  json out;
  s.to_json({"", "", ""}, out);
  return out;
}

json Chain::report() {
  const json& foot = t_.footer();
  // The run ends with the last FIFO activity (sim/run.cpp), all of it re-timed.
  Tick end = std::max(front_.last_time(), back_.last_time());
  for (const auto& f : fifos_) end = std::max({end, f->q.last_push(), f->q.last_pop()});
  json r = back_.report(t_, true, end);
  for (size_t k = 0; k < fifos_.size(); ++k) {
    const json& rec = foot.at("fifos").at(fifo_names_[k]);
    r["fifos"][fifo_names_[k]] = fifos_[k]->report(end, fifos_[k]->writer_blocked, rec.at("writer").get<std::string>(),
                                                   rec.at("reader").get<std::string>());
  }
  const double P = static_cast<double>(period_);
  for (const auto& sp : stages_) {
    Stage& s = *sp;
    json& pe = r["pes"][s.name];
    pe = s.pe.report(end);
    json sv = sim::KindHistogram::summary(s.service.histogram(sim::KindHistogram::kAll));
    sv["source"] = "cost_formula";
    json kinds;
    s.service.to_json({"", "", ""}, kinds);
    sv["by_kind"] = kinds["by_kind"];
    sv["utilisation"] = end ? sv["work"].get<double>() * P / static_cast<double>(end) : 0.0;
    pe["service_cycles"] = sv;
    if (s.stream_end.count()) pe["latency_stream_end_cycles"] = stat_json(s.stream_end);
    r["stats"][s.name] = {{"work_time", s.work(period_)}};
  }
  front_.report(r, end);
  return r;
}

// Every event of the trace through the chain; false at the first change.
bool run_all(const WorkTrace& t, Chain& c) {
  bool ok = true;
  t.for_each([&](const WorkItem& it) {
    if (ok) ok = c.event(it);
  });
  return ok && c.finish();
}

// What a finished (ok) or flagged pass of chain c gives.
Retimed result(const WorkTrace& t, Chain& c, bool ok) {
  Retimed out;
  out.events = c.events();
  if (!ok) {
    out.changed = c.changed();
    return out;
  }
  out.report = c.report();
  // A FIFO no part re-times (none in a plain run) keeps the recorded run's
  // entry: its maximum holds, its time shares are of the recorded run's length.
  json kept = json::array();
  for (const auto& [name, f] : out.report["fifos"].items())
    if (name.rfind("top.edflow.", 0) != 0 && name != kUsbFifo && name != kAerFifo && name != kDvsFifo)
      kept.push_back(name);
  out.report["retime"] = {{"trace", t.path()}, {"covered", kCovered}, {"events", out.events}, {"fifos_as_recorded", kept}};
  return out;
}

void plain_runs_only(const WorkTrace& t) {
  if (t.key().value("with_ps", false))
    throw std::invalid_argument("work trace " + t.path() + ": recorded with the PS running; the re-timer covers plain runs");
}

// One configuration of the multi-lane pass: its front end and chain.
struct Lane {
  Lane(const WorkTrace& t, const ChainParams& p, const BackEndParams& b)
      : front(t, p.aer, static_cast<size_t>(p.fifo.ip_throttle.get()), b.pl_period()), chain(t, p, b, front) {}
  FrontEnd front;
  Chain chain;
  bool ok = true;
};

// What the PEs' cost formulas read (Chain::cost) and the layout: lanes
// equal in it have every item's cost and service cycles in common (the
// FIFO depths, the clock and the front end's and back end's parameters
// change when an item is served, not for how many cycles).
json cost_key(const ChainParams& p) {
  json k = json::array();
  const auto put = [&](const auto& v) { k.push_back(v.get()); };
  p.sfast.visit(put);
  p.abmof.visit(put);
  k.push_back(p.npc);
  k.push_back(p.block);
  k.push_back(p.scales);
  k.push_back(p.ports);
  k.push_back(p.reorder);
  return k;
}

// Lanes of one cost key: a block's costs and service samples computed
// once, then each lane takes the block through its stages (one lane's
// FIFO rings and histograms in the cache at a time).
struct Group {
  std::vector<Lane*> live;
  std::vector<sim::KindHistogram> service;  // per stage, the lanes' common one
  bool solo = false;                        // one lane from the start

  // cost: scratch for event e's cost at stage k (e * stages + k), shared by the groups.
  void block(const std::vector<WorkItem>& items, std::vector<Cost>& cost) {
    if (live.empty()) return;
    if (solo) {  // nothing to share: the single pass's own loop, its own service histograms
      Lane& l = *live[0];
      for (size_t e = 0; l.ok && e < items.size(); ++e) l.ok = l.chain.event(items[e]);
      if (!l.ok) live.clear();
      return;
    }
    const Chain& first = live[0]->chain;
    const size_t S = service.size();
    cost.resize(items.size() * S);
    // Up to the first unscheduled clear (event bad_e, stage bad_k): the same for every lane.
    size_t bad_e = items.size(), bad_k = S;
    for (size_t e = 0; e < items.size() && bad_k == S; ++e)
      for (size_t k = 0; k < S; ++k) {
        const std::optional<Cost> c = first.cost_at(k, items[e].ip);
        if (!c) {
          bad_e = e, bad_k = k;
          break;
        }
        cost[e * S + k] = *c;
        service[k].add(static_cast<size_t>(first.kind(k, items[e].ip)), c->ii);
      }
    size_t n = 0;
    for (Lane* l : live) {
      Chain& c = l->chain;
      for (size_t e = 0; l->ok && e < bad_e; ++e)
        if ((l->ok = c.begin_event(items[e])))
          for (size_t k = 0; k < S; ++k) c.step_at(k, items[e], cost[e * S + k]);
      if (l->ok && bad_e < items.size() && (l->ok = c.begin_event(items[bad_e]))) {
        for (size_t k = 0; k < bad_k; ++k) c.step_at(k, items[bad_e], cost[bad_e * S + k]);
        l->ok = c.no_schedule(bad_k, items[bad_e]);
      }
      if (l->ok) live[n++] = l;
    }
    live.resize(n);
  }
};

}  // namespace

std::vector<Retimed> retime_chain_many(const WorkTrace& t, const std::vector<ChainParams>& p,
                                       const std::vector<BackEndParams>& back) {
  if (p.size() != back.size())
    throw std::invalid_argument(fmt::format("retime_chain_many: {} chain configurations but {} back-end ones",
                                            p.size(), back.size()));
  plain_runs_only(t);
  std::vector<Retimed> out(p.size());
  std::vector<std::unique_ptr<Lane>> lanes(p.size());
  std::vector<json> keys;
  std::vector<Group> groups;
  for (size_t i = 0; i < p.size(); ++i) {
    if (p[i].abmof.skip_when_half_full) {  // its SFAST runs ahead of ABMOF: a pass of its own
      out[i] = retime_chain(t, p[i], back[i]);
      continue;
    }
    lanes[i] = std::make_unique<Lane>(t, p[i], back[i]);
    const json key = cost_key(p[i]);
    size_t g = 0;
    while (g < keys.size() && keys[g] != key) ++g;
    if (g == keys.size()) {
      keys.push_back(key);
      groups.emplace_back();
      for (size_t k = 0; k < lanes[i]->chain.stage_count(); ++k) groups[g].service.push_back(lanes[i]->chain.service(k));
    }
    groups[g].live.push_back(lanes[i].get());
  }
  if (groups.empty()) return out;
  for (Group& g : groups) g.solo = g.live.size() == 1;
  WorkBlock b;
  std::vector<Cost> cost;
  const auto run = [&] {
    const std::vector<WorkItem>& items = b.items();
    for (Group& g : groups) g.block(items, cost);
    b.clear();
  };
  t.for_each([&](const WorkItem& it) {
    b.add(it);
    if (b.full()) run();
  });
  run();
  for (size_t i = 0; i < p.size(); ++i) {
    if (!lanes[i]) continue;
    Lane& l = *lanes[i];
    if (l.ok) {
      const size_t g = static_cast<size_t>(std::find(keys.begin(), keys.end(), cost_key(p[i])) - keys.begin());
      if (!groups[g].solo) l.chain.take_service(groups[g].service);
      l.ok = l.chain.finish();
    }
    out[i] = result(t, l.chain, l.ok);
  }
  return out;
}

Retimed retime_chain(const WorkTrace& t, const ChainParams& p, const BackEndParams& back) {
  plain_runs_only(t);
  FrontEnd front(t, p.aer, static_cast<size_t>(p.fifo.ip_throttle.get()), back.pl_period());
  Chain c(t, p, back, front);
  return result(t, c, run_all(t, c));
}

}  // namespace edflow::retime
