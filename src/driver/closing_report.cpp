#include "hvi/driver/closing_report.hpp"

#include <cstdio>

namespace hvi::driver {

namespace {

std::string percent(double share) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f %%", 100.0 * share);
  return text;
}

std::string joules(double e) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g J", e);
  return text;
}

}  // namespace

std::string describe_erosion(const ErodedElements& eroded) {
  static constexpr const char* kReasons[4] = {"inverted", "failed", "plastic strain", "time step"};
  std::string text = "eroded " + std::to_string(eroded.total) + (eroded.total == 1 ? " element:" : " elements:");
  const char* separator = " ";
  for (int bit = 0; bit < 4; ++bit) {
    if (eroded.by_reason[bit] == 0) continue;
    text += separator + std::string(kReasons[bit]) + " " + std::to_string(eroded.by_reason[bit]);
    separator = ", ";
  }
  return text;
}

std::vector<std::string> closing_report(const deck::Model& model, const Totals& totals) {
  std::vector<std::string> lines;
  if (totals.eroded_elements.total > 0) lines.push_back(describe_erosion(totals.eroded_elements));
  if (totals.ties_released > 0)
    lines.push_back(std::to_string(totals.ties_released) +
                    (totals.ties_released == 1 ? " tied particle was" : " tied particles were") +
                    " released when the element of its face eroded");
  std::vector<std::size_t> fem_bodies;  // with hourglass control
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    if (model.bodies[b].method != deck::Method::Fem) continue;
    const deck::FemSettings fem = model.fem_of(model.bodies[b]);
    // B-bar elements have no hourglass control; assumed-strain elements only their optional spring.
    const bool controlled = fem.element == deck::ElementKind::OnePoint ||
                            (fem.element == deck::ElementKind::AssumedStrain && fem.hourglass_coefficient > 0.0);
    if (controlled) fem_bodies.push_back(b);
  }
  if (fem_bodies.empty()) return lines;

  // A share needs an internal energy to be a share of; a body that has none (rigid motion, or
  // every element eroded) gets its energy alone.
  const auto share_of = [](double hourglass, double internal) {
    return internal > 0.0 ? percent(hourglass / internal) : joules(hourglass);
  };
  std::string line = "hourglass energy " + joules(totals.hourglass) + ", " +
                     (totals.internal > 0.0 ? percent(totals.hourglass / totals.internal) + " of the internal energy"
                                            : std::string("no internal energy"));
  if (fem_bodies.size() > 1 || model.bodies.size() > 1) {
    line += " (";
    for (std::size_t k = 0; k < fem_bodies.size(); ++k) {
      const std::size_t b = fem_bodies[k];
      line += (k ? ", " : "") + model.bodies[b].name + " " + share_of(totals.body_hourglass[b], totals.body_internal[b]);
    }
    line += ")";
  }
  lines.push_back(line);
  for (const std::size_t b : fem_bodies) {
    const double internal = totals.body_internal[b], hourglass = totals.body_hourglass[b];
    if (!(internal > 0.0) || hourglass <= kHourglassWarningShare * internal) continue;
    lines.push_back("warning: the hourglass energy of body " + model.bodies[b].name + " is " +
                    percent(hourglass / internal) + " of its internal energy, above the " +
                    percent(kHourglassWarningShare) +
                    " usually accepted: the hourglass control holds deformation its "
                    "elements do not resolve (a finer mesh there, docs/deck.md [fem])");
  }
  return lines;
}

}  // namespace hvi::driver
