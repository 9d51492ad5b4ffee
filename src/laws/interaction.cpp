#include "laws/interaction.hpp"

namespace cdem {

const char* to_string(InteractionState s) {
  switch (s) {
    case InteractionState::none: return "none";
    case InteractionState::intact: return "intact";
    case InteractionState::damaged: return "damaged";
    case InteractionState::broken: return "broken";
    case InteractionState::contact: return "contact";
  }
  return "none";
}

}  // namespace cdem
