#include "models/pe/stage_chain.h"

#include <stdexcept>
#include <string>

namespace edflow::pe {

StageBase::StageBase(const sc_core::sc_module_name& name, const sim::ClockDomain& clk)
    : Pe(name, clk) {
  SC_THREAD(run);
}

void StageBase::run() {
  if (!chain_) {
    while (advance()) {
    }
  } else if (chain_head_) {
    chain_->run();
  }
  // A later member of a chain: the head's thread runs it.
}

void StageBase::require_chain_head(const char* question) const {
  if (chain_ && !chain_head_)
    throw std::logic_error(std::string(name()) + " asks " + question +
                           " but is not the head of its stage chain (models/pe/stage_chain.h)");
}

StageChain::StageChain(std::vector<StageBase*> stages) : stages_(std::move(stages)) {
  if (stages_.empty()) throw std::invalid_argument("a stage chain needs at least one stage");
  for (size_t k = 0; k < stages_.size(); ++k) {
    StageBase& s = *stages_[k];
    if (s.chain_) throw std::invalid_argument(std::string(s.name()) + " is already in a stage chain");
    if (k > 0 && &s.input_fifo() != &stages_[k - 1]->output_fifo())
      throw std::invalid_argument(std::string(s.name()) + " reads " + s.input_fifo().path() +
                                  ", not what " + stages_[k - 1]->name() + " writes (" +
                                  stages_[k - 1]->output_fifo().path() + ")");
    s.chain_ = this;
    s.chain_head_ = k == 0;
    s.local().set_awaiting(&s.input_fifo());  // it starts out waiting for its first input
  }
}

void StageChain::run() {
  StageBase& head = *stages_.front();
  // The stages in locals: read through the member, the vector's ends were
  // loaded again after every (virtual) step, 12 instructions per stage and
  // item where 8 do.
  StageBase* const* const stages = stages_.data();
  const size_t n = stages_.size();
  while (head.chain_step())
    for (size_t k = 1; k < n && stages[k]->chain_step(); ++k) {
    }
  for (size_t k = 1; k < stages_.size(); ++k) {
    StageBase& s = *stages_[k];
    s.local().set_awaiting(nullptr);
    if (s.advance())  // item order leaves nothing behind in an inner FIFO
      throw std::logic_error(std::string(s.name()) + ": an item was left in " +
                             s.input_fifo().path() + " at the end of the stream");
  }
}

}  // namespace edflow::pe
