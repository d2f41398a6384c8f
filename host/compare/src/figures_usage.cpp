// The module-usage figure: per mission, a stacked bar per Habanero design (share of robot-steps
// in each behaviour over its evaluation runs) and a wider bar for the mean over the designs.
#include <algorithm>
#include <stdexcept>
#include <string>

#include "phormica/compare/figures.h"

namespace phormica::compare::figures {

namespace {

using plot::Anchor;
using plot::Canvas;
using plot::Colour;
using plot::Point;

constexpr Colour kInk{40, 40, 40};
constexpr Colour kMuted{110, 110, 110};
constexpr Colour kGrid{228, 228, 228};
constexpr Colour kAxis{90, 90, 90};
constexpr double kBar = 14, kGap = 3, kGroupGap = 30, kAllBar = 22;

using Share = std::array<double, pfsm::kBehaviourCount>;

size_t habanero_index(const Results& r) {
  for (size_t j = 0; j < r.methods.size(); ++j)
    if (r.methods[j] == Method::kHabanero) return j;
  throw std::invalid_argument("usage plot: Habanero is not among the methods");
}

// Bottom to top in behaviour order; `bottom` and `top` are the y of share 0 and 1.
void stacked_bar(Canvas& c, double x, double w, double bottom, double top, const Share& share) {
  double acc = 0;
  for (size_t b = 0; b < share.size(); ++b) {
    if (share[b] <= 0) continue;
    const double y0 = bottom + (top - bottom) * acc,
                 y1 = bottom + (top - bottom) * (acc + share[b]);
    c.rect(x, y1, w, y0 - y1, {behaviour_colour(static_cast<pfsm::Behaviour>(b)), 1},
           {plot::kWhite, 0.6});
    acc += share[b];
  }
}

double group_width(size_t designs) {
  return static_cast<double>(designs) * (kBar + kGap) + 6 + kAllBar;
}

void legend(Canvas& c, double y) {
  double width = 0;
  for (uint8_t b = 0; b < pfsm::kBehaviourCount; ++b)
    width += 16 + Canvas::text_width(behaviour_title(static_cast<pfsm::Behaviour>(b)), 10.5) + 14;
  double x = (c.width() - width) / 2;
  for (uint8_t b = 0; b < pfsm::kBehaviourCount; ++b) {
    const auto behaviour = static_cast<pfsm::Behaviour>(b);
    c.rect(x, y - 9, 11, 11, {behaviour_colour(behaviour), 1}, {plot::kWhite, 0});
    c.text({x + 15, y}, behaviour_title(behaviour), {10.5, Anchor::kStart, kInk});
    x += 16 + Canvas::text_width(behaviour_title(behaviour), 10.5) + 14;
  }
}

void share_axis(Canvas& c, double left, double right, double top, double bottom) {
  for (int p = 0; p <= 100; p += 20) {
    const double y = bottom + (top - bottom) * p / 100.0;
    c.line({left, y}, {right, y}, {kGrid, 1});
    c.text({left - 7, y + 4}, std::to_string(p) + "%", {11, Anchor::kEnd, kInk});
  }
  c.line({left, top}, {left, bottom}, {kAxis, 1.2});
  plot::TextStyle vertical{12, Anchor::kMiddle, kInk};
  vertical.vertical = true;
  c.text({18, (top + bottom) / 2}, "share of robot-steps", vertical);
}

// A mission's name under its group; a name wider than the group's share of the axis is broken at
// the space nearest its middle, so that neighbouring names never run into each other.
void mission_label(Canvas& c, double x, double y, double room, const std::string& title) {
  const plot::TextStyle style{12, Anchor::kMiddle, kInk, true};
  const size_t mid = title.size() / 2;
  size_t cut = std::string::npos;
  for (size_t k = 0; k < title.size(); ++k) {
    if (title[k] == ' ' && (cut == std::string::npos ||
                            (k > mid ? k - mid : mid - k) < (cut > mid ? cut - mid : mid - cut)))
      cut = k;
  }
  if (Canvas::text_width(title, style.size, true) + 8 <= room || cut == std::string::npos) {
    c.text({x, y}, title, style);
    return;
  }
  c.text({x, y}, title.substr(0, cut), style);
  c.text({x, y + 15}, title.substr(cut + 1), style);
}

}  // namespace

Canvas usage_plot(const Results& r) {
  const size_t h = habanero_index(r), designs = r.options.designs, missions = r.missions.size();
  const double left = 76, gw = group_width(designs);
  const double plot_w =
      static_cast<double>(missions) * gw + static_cast<double>(missions - 1) * kGroupGap;
  Canvas c(std::max(640.0, left + plot_w + 40), 450);
  const double top = 88, bottom = 370;
  c.text({c.width() / 2, 26}, "Habanero: time spent in each module",
         {17, Anchor::kMiddle, kInk, true});
  c.text({c.width() / 2, 45},
         "share of robot-steps per behaviour over the evaluation runs; one bar per design, then "
         "their mean",
         {11, Anchor::kMiddle, kMuted});
  legend(c, 70);
  share_axis(c, left, c.width() - 24, top, bottom);
  double x = left + (c.width() - 24 - left - plot_w) / 2;
  for (size_t m = 0; m < missions; ++m) {
    Share mean{};
    for (size_t d = 0; d < designs; ++d) {
      const Share& s = r.at(m, h, d).share;
      stacked_bar(c, x + static_cast<double>(d) * (kBar + kGap), kBar, bottom, top, s);
      for (size_t b = 0; b < s.size(); ++b) mean[b] += s[b] / static_cast<double>(designs);
      if (designs <= 12 || d % 5 == 4)
        c.text({x + static_cast<double>(d) * (kBar + kGap) + kBar / 2, bottom + 13},
               std::to_string(d + 1), {8.5, Anchor::kMiddle, kMuted});
    }
    const double all_x = x + static_cast<double>(designs) * (kBar + kGap) + 6;
    stacked_bar(c, all_x, kAllBar, bottom, top, mean);
    c.text({all_x + kAllBar / 2, bottom + 13}, "all", {8.5, Anchor::kMiddle, kMuted, true});
    mission_label(c, x + gw / 2, bottom + 32, gw + kGroupGap, r.missions[m].title);
    x += gw + kGroupGap;
  }
  c.text({c.width() / 2, c.height() - 12},
         "numbers: design index; modules in the thesis' order EXP STP GTC AVC WGL GTP AVP, bottom "
         "to top",
         {9.5, Anchor::kMiddle, kMuted});
  return c;
}

}  // namespace phormica::compare::figures
