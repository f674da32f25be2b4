#include "hvi/fem/erosion.hpp"

#include <algorithm>

namespace hvi::fem {

void mark_nodes_of_active_elements(const ElementSet& elements, std::span<std::uint8_t> node_active) {
  std::fill(node_active.begin(), node_active.end(), std::uint8_t{0});
  const auto eroded = elements.u8(elements.col.eroded);
  const auto conn = elements.connectivity();
  for (std::size_t e = 0; e < elements.n_owned; ++e) {
    if (eroded[e]) continue;
    for (int I = 0; I < 8; ++I) node_active[static_cast<std::size_t>(conn[8 * e + I])] = 1;
  }
}

}  // namespace hvi::fem
