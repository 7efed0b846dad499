// The firmware image the PS's instruction-set simulator runs: an ELF32
// executable for ARM (little-endian), read and checked here against the
// PS's memory before anything runs. Plain C++: the ELF header and program
// headers only (glibc's <elf.h> layouts), PT_LOAD segments by physical
// address, as a boot loader would copy them.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace edflow::davis {

// One region of the PS's memory a segment may be loaded into.
struct PsMemoryRegion {
  std::string name;  // "OCM", "DDR"
  uint32_t base;
  uint32_t size;
  bool contains(uint64_t addr, uint64_t len) const {
    return addr >= base && addr + len <= uint64_t{base} + size;
  }
};

struct FirmwareSegment {
  uint32_t addr;               // physical (load) address
  uint32_t mem_size;           // bytes in memory; beyond bytes.size() it is zero
  std::vector<uint8_t> bytes;  // the file's part
};

struct FirmwareImage {
  std::string path;
  uint32_t entry = 0;
  std::vector<FirmwareSegment> segments;
};

// Reads path; throws std::invalid_argument naming the file and what is
// wrong: not ELF, not ELF32 little-endian, not an executable, not ARM, no
// loadable segment, an entry point outside every segment, a segment
// outside the memory regions or beyond the end of the file.
FirmwareImage load_firmware_elf(const std::string& path, const std::vector<PsMemoryRegion>& memory);

}  // namespace edflow::davis
