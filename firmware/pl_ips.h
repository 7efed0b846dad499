/* Register-level operations on the PL IPs (addresses: edflow_regs.h). */
#ifndef EDFLOW_PL_IPS_H
#define EDFLOW_PL_IPS_H

#include <stdint.h>

/* A 64-bit status counter: high word read twice around the low word, so a
 * carry between the two reads is not torn. */
uint64_t ip_read64(uint32_t lo_addr, uint32_t hi_addr);

/* SFAST config writes: the mode bits with at most one value field (the
 * threshold and area-threshold fields share bits 15:8, so they go one at a
 * time; the IP keeps the last value it took). */
void sfast_write_modes(uint32_t modes);
void sfast_set_threshold(uint32_t modes, uint32_t threshold);
void sfast_set_area_threshold(uint32_t modes, uint32_t k);
void abmof_set_area_threshold(uint32_t k);
void abmof_set_average_target(uint32_t target);
/* Both IPs rotate their slices on their own area counts: k goes to both. */
void edflow_set_k(uint32_t sfast_modes, uint32_t k);

#endif /* EDFLOW_PL_IPS_H */
