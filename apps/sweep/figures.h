// Named figures of a run: the JSON report flattened into one number per
// name, the single vocabulary of scenario expectations and sweep columns
// (docs/scenarios.md lists the naming).
#pragma once
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace edflow::sweep {

using Figures = std::map<std::string, double>;

// Every figure the report holds. Names drop the SystemC root "top.":
//   run.events_in, run.simulated_time_s
//   fifo.<fifo>.{max,mean,depth,full_us,writer_blocked_us,rejected,pushes}
//   pe.<pe>.{items_in,items_out,busy_share,ii.<stat>,latency.<stat>}  (cycles)
//   drops.total, skips.total, drops.<place>.<reason>
//   output.{flow_vectors,corners,host_events}, latency.{p50,p95,p99,max}_us
//   registers.<ip>.<name>, replay.<counter>, findings.<code>
//   power.{total_w,edflow_dynamic_w,static_w,fixed_w}, resources.{bram18k,dsp48,lut,ff}
Figures flatten(const nlohmann::json& report);

// The figure's value; an unknown name throws, naming the closest known ones.
double figure(const Figures& f, const std::string& name);

// The known names nearest to `name` by edit distance, best first.
std::vector<std::string> closest(const Figures& f, const std::string& name, size_t n = 3);

}  // namespace edflow::sweep
