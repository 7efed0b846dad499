// The ARM firmware path's errors (docs/firmware_iss.md): a bad ELF is
// refused before the run with what is wrong; a firmware that faults stops
// the CPU with the address and the PC, the run ends (never a hang) and its
// report is marked incomplete. Images are hand-assembled (arm_image.h), so
// these tests need no cross compiler.
#include <elf.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include <gtest/gtest.h>

#include "platforms/davis346zynq/ps/ps_iss.h"
#include "sim/interrupt.h"
#include "tests/firmware/arm_image.h"
#include "tests/firmware/camera_run.h"
#include "tests/support/isolated.h"

using namespace edflow;
using nlohmann::json;
namespace arm = test::arm;

namespace {

const std::string kInput = std::string(EDFLOW_SHARED_DIR) + "/data/davis346-sample.aedat4";

std::string temp_path(const std::string& name) {
  return std::string(EDFLOW_BINARY_DIR) + "/iss_err_" + name + "_" + std::to_string(::getpid()) + ".elf";
}

// The loader's message for these bytes ("" if it accepts them).
std::string load_error(const std::string& name, const std::vector<uint8_t>& bytes) {
  const std::string path = test::write_bytes(temp_path(name), bytes);
  std::string msg;
  try {
    davis::load_firmware_elf(path, davis::PsIss::memory(davis::PsConfig{}));
  } catch (const std::invalid_argument& e) {
    msg = e.what();
  }
  std::filesystem::remove(path);
  return msg;
}

test::ElfSpec loop_image() {
  test::ElfSpec s;
  s.code = {arm::kWfi, arm::kBranchSelf};
  return s;
}

// A run of the camera (50 ms of the sample) with the PS on this image;
// ctrl_c_after_ms > 0: as if Ctrl-C were pressed then (wall time).
json run_image(const std::string& name, const std::vector<uint32_t>& code,
               const std::vector<std::string>& sets = {}, int ctrl_c_after_ms = 0) {
  test::ElfSpec spec;
  spec.code = code;
  const std::string elf = test::write_bytes(temp_path(name), test::elf_bytes(spec));
  json j = test::run_camera(name, [&](davis::RunRequest& req, const std::string& stem) {
    req.input = kInput;
    req.replay.to_us = 50'000;
    req.firmware = elf;
    req.assignments = sets;
    if (ctrl_c_after_ms > 0)
      std::thread([ctrl_c_after_ms] {
        std::this_thread::sleep_for(std::chrono::milliseconds(ctrl_c_after_ms));
        sim::set_interrupt_requested(true);
      }).detach();
    test::write_file(req.console_script = stem + ".script", "at 1 ms keys \"h\"\n");
  });
  std::filesystem::remove(elf);
  return j;
}

void expect_fault(const json& j, const std::string& what) {
  ASSERT_FALSE(j["ok"].get<bool>()) << "the fault was not reported";
  const std::string err = j["error"].get<std::string>();
  EXPECT_NE(err.find(what), std::string::npos) << err << "\nexpected: " << what;
  EXPECT_EQ(j["report"]["run"]["status"], "incomplete");
  EXPECT_EQ(j["report"]["run"]["error"], err);
  EXPECT_EQ(j["report"]["output"]["ps"]["iss"]["error"], err);
}

}  // namespace

TEST(IssElf, AGoodImageLoads) { EXPECT_EQ(load_error("good", test::elf_bytes(loop_image())), ""); }

TEST(IssElf, NotAnElf) {
  EXPECT_NE(load_error("text", {'h', 'e', 'l', 'l', 'o', '\n'}).find("not an ELF file"), std::string::npos);
}

TEST(IssElf, Elf64) {
  auto b = test::elf_bytes(loop_image());
  b[EI_CLASS] = ELFCLASS64;
  EXPECT_NE(load_error("elf64", b).find("ELF64"), std::string::npos);
}

TEST(IssElf, WrongMachine) {
  auto s = loop_image();
  s.machine = 62;  // x86-64
  EXPECT_NE(load_error("x86", test::elf_bytes(s)).find("machine 62 is not ARM"), std::string::npos);
}

TEST(IssElf, NoEntry) {
  auto s = loop_image();
  s.entry = 0;
  EXPECT_NE(load_error("noentry", test::elf_bytes(s)).find("no entry point"), std::string::npos);
  s.entry = 0x00200000;
  EXPECT_NE(load_error("badentry", test::elf_bytes(s)).find("entry point 0x00200000 is not in a loaded segment"),
            std::string::npos);
}

TEST(IssElf, SegmentOutsideMemory) {
  auto s = loop_image();
  s.load_addr = s.entry = 0x30000000;  // beyond the 512 MB of DDR
  const std::string e = load_error("outside", test::elf_bytes(s));
  EXPECT_NE(e.find("segment 0x30000000..0x30000007 is outside the PS's memory"), std::string::npos) << e;
}

TEST(IssElf, Truncated) {
  auto b = test::elf_bytes(loop_image());
  b.resize(b.size() - 4);
  EXPECT_NE(load_error("truncated", b).find("beyond the end of the file"), std::string::npos);
}

TEST(IssElf, ARunWithABadElfStopsBeforeItStarts) {
  auto s = loop_image();
  s.machine = 62;
  const std::string elf = test::write_bytes(temp_path("run_x86"), test::elf_bytes(s));
  auto r = test::run_isolated([&] {
    davis::RunRequest req;
    req.progress = false;
    req.input = kInput;
    req.firmware = elf;
    req.console_script = elf;  // never read: the image is refused first
    davis::run_platform(req);
    return json("ran");
  });
  std::filesystem::remove(elf);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("machine 62 is not ARM"), std::string::npos) << r.error;
}

// ---- faults while running: the address and the PC, the run ends --------

TEST(IssFault, MisalignedAccess) {
  auto code = arm::load_imm(1, 0x43C60021);
  code.push_back(arm::ldr(0, 1, 0));  // at 0x00100008
  expect_fault(run_image("misaligned", code), "misaligned read of 0x43c60021 (PC 0x00100008)");
}

TEST(IssFault, NarrowAccess) {
  auto code = arm::load_imm(1, 0x43C60000);
  code.push_back(arm::ldrh(0, 1, 0x20));
  expect_fault(run_image("narrow", code), "2-byte read of 0x43c60020: the registers take 32-bit accesses (PC 0x00100008)");
}

TEST(IssFault, UnmappedData) {
  auto code = arm::load_imm(1, 0x30000000);
  code.push_back(arm::str(0, 1, 0));
  expect_fault(run_image("unmapped", code), "4-byte write of 0x30000000: nothing mapped there (PC 0x00100008)");
}

TEST(IssFault, FetchOutsideMemory) {
  auto code = arm::load_imm(1, 0x20000000);
  code.push_back(arm::bx(1));
  expect_fault(run_image("fetch", code), "instruction fetch from 0x20000000, outside memory (PC 0x20000000)");
}

TEST(IssFault, NoPlRegisterIsADataAbort) {
  auto code = arm::load_imm(1, 0x43C70000);  // between the PL's windows
  code.push_back(arm::ldr(0, 1, 0));
  expect_fault(run_image("decerr", code),
               "data abort: the read of 0x43c70000 was answered with an error (no PL register) (PC 0x00100008)");
}

TEST(IssFault, NoPsRegister) {
  auto code = arm::load_imm(1, 0xE0000040);  // past the UART's last register
  code.push_back(arm::ldr(0, 1, 0));
  expect_fault(run_image("nopsreg", code), "read of 0xe0000040: no register modelled there (PC 0x00100008)");
}

TEST(IssFault, UndefinedInstruction) {
  expect_fault(run_image("udf", {arm::kUdf}), "undefined instruction");
}

TEST(IssFault, UnknownSvc) {
  expect_fault(run_image("svc", {arm::svc(1)}), "SVC #0x1: the PS model provides only SVC #0x5d");
}

TEST(IssFault, InstructionBudget) {
  expect_fault(run_image("budget", {arm::kBranchSelf}, {"ps.iss_max_instructions=100000"}),
               "the instruction budget ps.iss_max_instructions = 100000 is spent (PC 0x00100000)");
}

// ---- never a hang --------------------------------------------------------

TEST(IssEnd, AWfiNothingCanEndStillLetsTheRunEnd) {
  const json j = run_image("lone_wfi", {arm::kWfi, 0xEAFFFFFDu /* b to the wfi */});
  ASSERT_TRUE(j["ok"].get<bool>()) << j["error"];
  EXPECT_EQ(j["report"]["run"]["status"], "completed");
  EXPECT_GT(j["report"]["output"]["ps"]["iss"]["wfi"]["count"].get<int>(), 10);
}

TEST(IssEnd, AFirmwareThatNeverIdlesIsStoppedAfterThePlFinished) {
  const json j = run_image("busy", {arm::kBranchSelf}, {"ps.iss_drain_ms=5"});
  ASSERT_TRUE(j["ok"].get<bool>()) << j["error"];
  const std::string status = j["report"]["output"]["ps"]["iss"]["status"];
  EXPECT_NE(status.find("did not idle within ps.iss_drain_ms = 5 ms"), std::string::npos) << status;
}

TEST(IssEnd, CtrlCStopsAFirmwareThatNeverIdles) {
  // Without Ctrl-C this runs until the budget: 2e10 instructions.
  const json j = run_image("ctrl_c", {arm::kBranchSelf}, {"ps.iss_drain_ms=1e6"}, 300);
  ASSERT_TRUE(j["ok"].get<bool>()) << j["error"];
  EXPECT_EQ(j["report"]["run"]["status"], "interrupted");
  EXPECT_EQ(j["report"]["output"]["ps"]["iss"]["status"], "stopped: interrupted (Ctrl-C)");
}
