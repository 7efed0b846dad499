#include "platforms/davis346zynq/ps/ps_iss_elf.h"

#include <elf.h>

#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include <fmt/format.h>

namespace edflow::davis {

namespace {

[[noreturn]] void bad(const std::string& path, const std::string& what) {
  throw std::invalid_argument(fmt::format("--firmware {}: {}", path, what));
}

std::vector<uint8_t> read_all(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) bad(path, "cannot be opened");
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

template <class T>
T read_at(const std::vector<uint8_t>& file, uint64_t off, const std::string& path, const char* what) {
  if (off + sizeof(T) > file.size()) bad(path, fmt::format("truncated: the {} is beyond the end of the file", what));
  T v;
  std::memcpy(&v, file.data() + off, sizeof v);
  return v;
}

void check_header(const Elf32_Ehdr& h, const std::string& path) {
  if (std::memcmp(h.e_ident, ELFMAG, SELFMAG) != 0) bad(path, "not an ELF file");
  if (h.e_ident[EI_CLASS] != ELFCLASS32)
    bad(path, h.e_ident[EI_CLASS] == ELFCLASS64 ? "ELF64: the Cortex-A9 needs an ELF32 image"
                                                 : "not an ELF32 file");
  if (h.e_ident[EI_DATA] != ELFDATA2LSB) bad(path, "big-endian: the PS runs little-endian");
  if (h.e_type != ET_EXEC) bad(path, fmt::format("ELF type {} is not an executable (ET_EXEC)", h.e_type));
  if (h.e_machine != EM_ARM)
    bad(path, fmt::format("machine {} is not ARM (EM_ARM = 40): build with arm-none-eabi-gcc", h.e_machine));
  if (h.e_phnum == 0) bad(path, "no program headers: nothing to load");
  if (h.e_phentsize != sizeof(Elf32_Phdr)) bad(path, fmt::format("program header size {} is not 32", h.e_phentsize));
}

const PsMemoryRegion* region_of(const std::vector<PsMemoryRegion>& memory, uint64_t addr, uint64_t len) {
  for (auto& r : memory)
    if (r.contains(addr, len)) return &r;
  return nullptr;
}

std::string memory_list(const std::vector<PsMemoryRegion>& memory) {
  std::string s;
  for (auto& r : memory)
    s += fmt::format("{}{} {:#010x}..{:#010x}", s.empty() ? "" : ", ", r.name, r.base,
                     uint64_t{r.base} + r.size - 1);
  return s;
}

FirmwareSegment load_segment(const std::vector<uint8_t>& file, const Elf32_Phdr& p, const std::string& path,
                             const std::vector<PsMemoryRegion>& memory) {
  if (p.p_filesz > p.p_memsz) bad(path, fmt::format("segment at {:#010x}: file size above memory size", p.p_paddr));
  if (uint64_t{p.p_offset} + p.p_filesz > file.size())
    bad(path, fmt::format("segment at {:#010x} is beyond the end of the file (truncated?)", p.p_paddr));
  if (p.p_memsz > 0 && !region_of(memory, p.p_paddr, p.p_memsz))
    bad(path, fmt::format("segment {:#010x}..{:#010x} is outside the PS's memory ({})", p.p_paddr,
                          uint64_t{p.p_paddr} + p.p_memsz - 1, memory_list(memory)));
  FirmwareSegment s{p.p_paddr, p.p_memsz, {}};
  s.bytes.assign(file.begin() + p.p_offset, file.begin() + p.p_offset + p.p_filesz);
  return s;
}

}  // namespace

FirmwareImage load_firmware_elf(const std::string& path, const std::vector<PsMemoryRegion>& memory) {
  const std::vector<uint8_t> file = read_all(path);
  if (file.size() < EI_NIDENT || std::memcmp(file.data(), ELFMAG, SELFMAG) != 0) bad(path, "not an ELF file");
  const auto h = read_at<Elf32_Ehdr>(file, 0, path, "ELF header");
  check_header(h, path);
  FirmwareImage img;
  img.path = path;
  img.entry = h.e_entry;
  for (unsigned i = 0; i < h.e_phnum; ++i) {
    const auto p = read_at<Elf32_Phdr>(file, uint64_t{h.e_phoff} + uint64_t{i} * sizeof(Elf32_Phdr), path,
                                       "program header table");
    if (p.p_type == PT_LOAD && p.p_memsz > 0) img.segments.push_back(load_segment(file, p, path, memory));
  }
  if (img.segments.empty()) bad(path, "no loadable (PT_LOAD) segment");
  bool entry_loaded = false;
  for (auto& s : img.segments)
    entry_loaded |= (img.entry & ~1u) >= s.addr && (img.entry & ~1u) < uint64_t{s.addr} + s.bytes.size();
  if (img.entry == 0 && !entry_loaded) bad(path, "no entry point (e_entry is 0 and nothing is loaded there)");
  if (!entry_loaded)
    bad(path, fmt::format("the entry point {:#010x} is not in a loaded segment", img.entry));
  return img;
}

}  // namespace edflow::davis
