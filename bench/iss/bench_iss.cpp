// Speed of the ARM firmware path: MIPS of the instruction-set simulator
// inside a platform run, GP0 accesses per second (each a TLM b_transport),
// and the slowdown of a console-script run with the shipped ELF against
// the host-compiled firmware. Each figure is the CPU time (user + system)
// of child edflow-vp runs, so other load on the machine matters less than
// for wall time; the ISS's share is a run's time minus that of the same run
// with the host firmware.
#include <sys/resource.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "tests/firmware/arm_image.h"

namespace {

using nlohmann::json;
namespace arm = edflow::test::arm;

const std::string kVp = EDFLOW_VP_PATH;
const std::string kSample = std::string(EDFLOW_SHARED_DIR) + "/data/davis346-sample.aedat4";
const std::string kDemo = std::string(EDFLOW_SHARED_DIR) + "/data/davis346-emlb-demo01.aedat4";

double cpu_seconds(const rusage& r) {
  return static_cast<double>(r.ru_utime.tv_sec + r.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(r.ru_utime.tv_usec + r.ru_stime.tv_usec);
}

// CPU time of one edflow-vp run (its exit status is not checked: a budget
// stop exits 1 by design); its report is read back.
double run_vp(const std::string& args, const std::string& report, json* out) {
  rusage before{}, after{};
  getrusage(RUSAGE_CHILDREN, &before);
  const std::string cmd = fmt::format("'{}' run {} -q -r '{}' > /dev/null 2>&1", kVp, args, report);
  if (std::system(cmd.c_str()) == -1) throw std::runtime_error("cannot run " + kVp);
  getrusage(RUSAGE_CHILDREN, &after);
  std::ifstream f(report);
  if (!(f >> *out)) throw std::runtime_error("no report from: " + cmd);
  return cpu_seconds(after) - cpu_seconds(before);
}

enum class Loop { kAlu, kDdrStore, kGp0Read };

// Two or three instructions looping for ever; r1 holds a DDR word's
// address, or SFAST's events-in counter in the GP0 window.
std::string loop_elf(const std::string& path, Loop kind) {
  constexpr uint32_t kAdd = 0xE2800001u;  // add r0, r0, #1
  edflow::test::ElfSpec s;
  s.code = arm::load_imm(1, kind == Loop::kGp0Read ? 0x43C50018u : 0x00200000u);
  if (kind == Loop::kAlu) s.code.insert(s.code.end(), {kAdd, 0xEAFFFFFDu /* b to the add */});
  if (kind == Loop::kDdrStore) s.code.insert(s.code.end(), {kAdd, arm::str(0, 1, 0), 0xEAFFFFFCu});
  if (kind == Loop::kGp0Read) s.code.insert(s.code.end(), {arm::ldr(0, 1, 0), 0xEAFFFFFDu});
  return edflow::test::write_bytes(path, edflow::test::elf_bytes(s));
}

void iss_rates(const std::string& dir, bool quick, json& j) {
  const std::string script = dir + "/tick.txt";
  std::ofstream(script) << "at 1 ms keys \"h\"\n";
  const std::string common = fmt::format("-i '{}' --script '{}' --set ps.iss_drain_ms=1e6", kSample, script);
  json rep;
  const double base = run_vp(common + " --firmware host", dir + "/base.json", &rep);
  const auto loop = [&](const char* name, Loop kind, int64_t n) {
    const double t = run_vp(fmt::format("{} --firmware '{}' --set ps.iss_max_instructions={}", common,
                                        loop_elf(dir + "/" + name + ".elf", kind), n),
                            dir + "/" + name + ".json", &rep);
    const auto insns = rep["output"]["ps"]["iss"]["instructions"].get<double>();
    j[name] = {{"instructions", insns}, {"cpu_s", t}, {"mips", insns / (t - base) / 1e6}};
  };
  j["base_cpu_s"] = base;
  loop("alu_loop", Loop::kAlu, quick ? 100'000'000 : 1'000'000'000);
  loop("ddr_store_loop", Loop::kDdrStore, quick ? 30'000'000 : 300'000'000);
  loop("gp0_loop", Loop::kGp0Read, quick ? 400'000 : 4'000'000);
  const double gp0_reads = rep["output"]["ps"]["iss"]["mmio"]["sfast.events_in_lo"]["reads"].get<double>();
  j["gp0_loop"]["reads"] = gp0_reads;
  j["gp0_loop"]["reads_per_s"] = gp0_reads / (j["gp0_loop"]["cpu_s"].get<double>() - base);
}

void slowdown(const std::string& dir, json& j) {
  const std::string args =
      fmt::format("-i '{}' --script '{}/firmware/examples/console_changes.txt'", kDemo, EDFLOW_SOURCE_DIR);
  json host, armr;
  const double t_host = run_vp(args + " --firmware host", dir + "/host.json", &host);
  const double t_arm = run_vp(args, dir + "/arm.json", &armr);
  const bool on_arm = armr["output"]["ps"].value("firmware", "") == "arm";
  j["console_script"] = {{"host_cpu_s", t_host},
                         {"arm_cpu_s", on_arm ? json(t_arm) : json(nullptr)},
                         {"slowdown", on_arm ? json(t_arm / t_host) : json(nullptr)},
                         {"arm_instructions", on_arm ? armr["output"]["ps"]["iss"]["instructions"] : json(nullptr)},
                         {"note", on_arm ? "" : "edflow-firmware.elf not built: no ARM run"}};
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  std::string json_out;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") quick = true;
    else if (a == "--json" && i + 1 < argc) json_out = argv[++i];
    else {
      std::cerr << "usage: bench_iss [--quick] [--json FILE]\n";
      return 2;
    }
  }
  const std::string dir = std::string(EDFLOW_BINARY_DIR) + "/bench/iss_work_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  json j;
  try {
    iss_rates(dir, quick, j);
    slowdown(dir, j);
  } catch (const std::exception& e) {
    std::cerr << "bench_iss: " << e.what() << "\n";
    return 1;
  }
  std::filesystem::remove_all(dir);
  std::cout << fmt::format(
      "ISS, ALU loop (add, branch): {:.0f} MIPS\n"
      "ISS, DDR store loop (add, store, branch): {:.0f} MIPS\n"
      "ISS, GP0 read loop (load: a b_transport, branch): {:.2f} M reads/s\n"
      "console_changes.txt on demo01: host {:.2f} s, ARM {} CPU s\n",
      j["alu_loop"]["mips"].get<double>(), j["ddr_store_loop"]["mips"].get<double>(),
      j["gp0_loop"]["reads_per_s"].get<double>() / 1e6,
      j["console_script"]["host_cpu_s"].get<double>(),
      j["console_script"]["arm_cpu_s"].is_null()
          ? std::string("(no ELF)")
          : fmt::format("{:.2f} (x{:.2f})", j["console_script"]["arm_cpu_s"].get<double>(),
                        j["console_script"]["slowdown"].get<double>()));
  if (!json_out.empty()) std::ofstream(json_out) << j.dump(2) << "\n";
  return 0;
}
