#include "retime/chain_retimer.h"

#include <fmt/format.h>

#include <deque>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "models/pe/abmof_cost.h"
#include "models/pe/sfast_cost.h"
#include "retime/back_end.h"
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
  std::optional<Cost> cost(const Stage& s, const IpWork& ip) const;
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
};

// The front end (front_end_retimer.h) times event i's write into the IP
// input FIFO, the DAVIS controller's pauses for its full flag included.
bool Chain::feed(uint64_t i, const WorkItem& it) {
  if (front_.event(it, *fifos_[0])) return true;
  changed_ = front_.changed();
  changed_->ip_output = i;
  return false;
}

std::optional<Cost> Chain::cost(const Stage& s, const IpWork& ip) const {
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
  const Tick P = period_;
  Tick upstream_end = 0;  // the token's stream_end (none enters SFAST or ABMOF)
  const size_t n = stages_.size();
  for (size_t k = from; k < to; ++k) {
    Stage& s = *stages_[k];
    const Tick r = fifos_[k]->read(s.pe.ready());
    s.pe.begin(r);
    if (k == split_ && skip_ && (it.ip.matched || it.ip.skipped)) {
      // This event plus those still waiting behind it (DvsInterface::process).
      const size_t level = fifos_[k]->q.count_written_by(r) + 1;
      if ((2 * level >= fifos_[k]->q.depth()) != it.ip.skipped)
        return change(it, i, s.name, it.ip.skipped ? "the half-full skip of the recorded run would not happen"
                                                   : "a half-full skip the recorded run did not have");
    }
    const std::optional<Cost> c = cost(s, it.ip);
    if (!c)
      return change(it, i, s.name, "more slice words to clear than its closed-form schedule covers (RWSlices' "
                                   "per-access schedule, not re-timed)");
    s.service.add(static_cast<size_t>(kind_at(s.kind, it.ip)), c->ii);
    Tick end = r + P * c->ii;
    uint64_t busy = c->ii;
    if (upstream_end && upstream_end + P > end) {
      end = upstream_end + P;
      busy = (end - r) / P;
    }
    upstream_end = c->streaming ? end : 0;
    const uint64_t latency = c->streaming ? c->latency : std::max(c->latency, busy);
    const Tick want = s.pe.want(P * latency);
    const Tick w = k + 1 < n ? fifos_[k + 1]->write_blocking(want) : back_.event_from_chain(it, want);
    s.pe.emitted(want, w);
    if (c->streaming) s.stream_end.sample(end - r + (w - want));
    s.pe.retire(P * busy);
  }
  return true;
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

}  // namespace

Retimed retime_chain(const WorkTrace& t, const ChainParams& p, const BackEndParams& back) {
  if (t.key().value("with_ps", false))
    throw std::invalid_argument("work trace " + t.path() + ": recorded with the PS running; the re-timer covers plain runs");
  FrontEnd front(t, p.aer, static_cast<size_t>(p.fifo.ip_throttle.get()), back.pl_period());
  Chain c(t, p, back, front);
  Retimed out;
  const bool ok = run_all(t, c);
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

}  // namespace edflow::retime
