// A level of the SystemC hierarchy that has no behaviour of its own: a box
// of the block diagram that holds PEs (SFAST, ABMOF, one ABMOF scale, the
// DAVIS controller). SystemC parents a module to the module whose
// constructor is running, so the PEs `build` makes while the block is being
// constructed become its children and are named after the diagram
// (top.edflow.abmof.s1.col_sad).
#pragma once
#include <functional>

#include <systemc>

namespace edflow::sim {

class Block : public sc_core::sc_module {
 public:
  Block(const sc_core::sc_module_name& name, const std::function<void(Block&)>& build)
      : sc_module(name) {
    build(*this);
  }
  const char* kind() const override { return "edflow::sim::Block"; }
};

}  // namespace edflow::sim
