#include "interpolation.h"

#include <fmt/format.h>

namespace shadestep {

void interpolate(Derivation& d, Weights weights, const Interpolation& w) {
  const ExprPtr u = ref(w.ratio), one_minus_u = sub(num(1), ref(w.ratio));
  // The swapped-weights mistake gives each end the other's weight: the other convention.
  const bool swapped = d.makes(Mistake::SwappedWeights);
  const bool notes = (weights == Weights::Notes) != swapped;
  d.add_step(w.id, w.technique, w.title, w.symbol,
             add({mul({notes ? u : one_minus_u, ref(w.from)}), mul({notes ? one_minus_u : u, ref(w.to)})}));
  if (swapped) d.mark_mistaken();
  if (weights == Weights::Notes && !swapped && w.explain_convention) {
    d.remark(fmt::format(
        "This is the notes' formula: it gives {0} the weight {2} and {1} the weight 1 − {2}, the reverse "
        "of plain linear interpolation, which gives {0} the weight 1 − {2} so that the value is {0}'s "
        "when the point is at {0}. Every interpolation here follows the notes in the same way.",
        w.from_name, w.to_name, w.ratio_words));
  }
}

}  // namespace shadestep
