#include "firmware/pl_ips.h"

#include "firmware/edflow_regs.h"
#include "firmware/hal.h"

/* SFAST config bits (DESIGN.md "Registers"). */
#define SFAST_CFG_THRESHOLD 0x4u
#define SFAST_CFG_AREA 0x8u
#define ABMOF_CFG_AREA 0x1u
#define ABMOF_CFG_TARGET 0x2u

uint64_t ip_read64(uint32_t lo_addr, uint32_t hi_addr) {
  uint32_t hi = hal_reg_read(hi_addr);
  uint32_t lo = hal_reg_read(lo_addr);
  uint32_t hi2 = hal_reg_read(hi_addr);
  if (hi2 != hi) lo = hal_reg_read(lo_addr); /* the low word wrapped in between */
  return ((uint64_t)hi2 << 32) | lo;
}

void sfast_write_modes(uint32_t modes) { hal_reg_write(EDFLOW_SFAST_CONFIG, modes & 0x3u); }

void sfast_set_threshold(uint32_t modes, uint32_t threshold) {
  hal_reg_write(EDFLOW_SFAST_CONFIG, (modes & 0x3u) | SFAST_CFG_THRESHOLD | ((threshold & 0xFFu) << 8));
}

void sfast_set_area_threshold(uint32_t modes, uint32_t k) {
  hal_reg_write(EDFLOW_SFAST_CONFIG, (modes & 0x3u) | SFAST_CFG_AREA | ((k & 0xFFFFu) << 8));
}

void abmof_set_area_threshold(uint32_t k) {
  hal_reg_write(EDFLOW_ABMOF_CONFIG, ABMOF_CFG_AREA | ((k & 0xFFFFu) << 8));
}

void abmof_set_average_target(uint32_t target) {
  hal_reg_write(EDFLOW_ABMOF_CONFIG, ABMOF_CFG_TARGET | ((target & 0xFFFFu) << 8));
}

void edflow_set_k(uint32_t sfast_modes, uint32_t k) {
  abmof_set_area_threshold(k);
  sfast_set_area_threshold(sfast_modes, k);
}
