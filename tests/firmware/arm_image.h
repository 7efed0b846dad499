// Small ARM firmware images for the ISS tests, written without a cross
// compiler: hand-assembled ARM-state words in one PT_LOAD segment of an
// ELF32 executable, and ways to break such a file.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace edflow::test {

// ARM (A32) encodings of the few instructions the tests need.
namespace arm {
uint32_t movw(unsigned rd, uint32_t imm16);
uint32_t movt(unsigned rd, uint32_t imm16);
// rd = value (movw + movt)
std::vector<uint32_t> load_imm(unsigned rd, uint32_t value);
uint32_t ldr(unsigned rt, unsigned rn, uint32_t offset);  // ldr rt, [rn, #offset]
uint32_t str(unsigned rt, unsigned rn, uint32_t offset);  // str rt, [rn, #offset]
uint32_t ldrh(unsigned rt, unsigned rn, uint32_t offset);  // ldrh rt, [rn, #offset]
uint32_t bx(unsigned rm);
constexpr uint32_t kBranchSelf = 0xEAFFFFFEu;  // b .
constexpr uint32_t kWfi = 0xE320F003u;
constexpr uint32_t kUdf = 0xE7F000F0u;          // permanently undefined
uint32_t svc(uint32_t imm24);
}  // namespace arm

struct ElfSpec {
  uint32_t load_addr = 0x00100000;  // DDR (zynq_ps.h)
  uint32_t entry = 0x00100000;
  uint16_t machine = 40;  // EM_ARM
  std::vector<uint32_t> code;
};

// The bytes of an ELF32 executable holding spec.code at load_addr.
std::vector<uint8_t> elf_bytes(const ElfSpec& spec);
// Writes bytes to path, returns path.
std::string write_bytes(const std::string& path, const std::vector<uint8_t>& bytes);

}  // namespace edflow::test
