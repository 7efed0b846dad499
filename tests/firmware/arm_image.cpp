#include "tests/firmware/arm_image.h"

#include <elf.h>

#include <cstring>
#include <fstream>

namespace edflow::test {

namespace arm {
uint32_t movw(unsigned rd, uint32_t v) { return 0xE3000000u | ((v >> 12) & 0xFu) << 16 | rd << 12 | (v & 0xFFFu); }
uint32_t movt(unsigned rd, uint32_t v) { return 0xE3400000u | ((v >> 12) & 0xFu) << 16 | rd << 12 | (v & 0xFFFu); }
std::vector<uint32_t> load_imm(unsigned rd, uint32_t value) {
  return {movw(rd, value & 0xFFFFu), movt(rd, value >> 16)};
}
uint32_t ldr(unsigned rt, unsigned rn, uint32_t off) { return 0xE5900000u | rn << 16 | rt << 12 | (off & 0xFFFu); }
uint32_t str(unsigned rt, unsigned rn, uint32_t off) { return 0xE5800000u | rn << 16 | rt << 12 | (off & 0xFFFu); }
uint32_t ldrh(unsigned rt, unsigned rn, uint32_t off) {
  return 0xE1D000B0u | rn << 16 | rt << 12 | (off & 0xF0u) << 4 | (off & 0xFu);
}
uint32_t bx(unsigned rm) { return 0xE12FFF10u | rm; }
uint32_t svc(uint32_t imm24) { return 0xEF000000u | (imm24 & 0xFFFFFFu); }
}  // namespace arm

std::vector<uint8_t> elf_bytes(const ElfSpec& spec) {
  Elf32_Ehdr h{};
  std::memcpy(h.e_ident, ELFMAG, SELFMAG);
  h.e_ident[EI_CLASS] = ELFCLASS32;
  h.e_ident[EI_DATA] = ELFDATA2LSB;
  h.e_ident[EI_VERSION] = EV_CURRENT;
  h.e_type = ET_EXEC;
  h.e_machine = spec.machine;
  h.e_version = EV_CURRENT;
  h.e_entry = spec.entry;
  h.e_phoff = sizeof h;
  h.e_ehsize = sizeof h;
  h.e_phentsize = sizeof(Elf32_Phdr);
  h.e_phnum = 1;
  Elf32_Phdr p{};
  p.p_type = PT_LOAD;
  p.p_offset = sizeof h + sizeof p;
  p.p_vaddr = p.p_paddr = spec.load_addr;
  p.p_filesz = p.p_memsz = static_cast<uint32_t>(4 * spec.code.size());
  p.p_flags = PF_R | PF_X;
  p.p_align = 4;
  std::vector<uint8_t> out(sizeof h + sizeof p + 4 * spec.code.size());
  std::memcpy(out.data(), &h, sizeof h);
  std::memcpy(out.data() + sizeof h, &p, sizeof p);
  std::memcpy(out.data() + sizeof h + sizeof p, spec.code.data(), 4 * spec.code.size());
  return out;
}

std::string write_bytes(const std::string& path, const std::vector<uint8_t>& bytes) {
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()),
                                              static_cast<std::streamsize>(bytes.size()));
  return path;
}

}  // namespace edflow::test
