#include "cwPartTyping.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace cw
{
namespace
{

/// Logistic step at x0 of width w.
double Step(double x, double x0, double w)
{
  return 1.0 / (1.0 + std::exp(-(x - x0) / w));
}

double SafeLog(double x)
{
  return std::log(std::max(x, 1e-12));
}

} // namespace

PartTyping ClassifyPart(const ShapeMeasures& m, const PartTypingParameters& p)
{
  const double revolution = Step(-SafeLog(m.CylinderResidual), -SafeLog(p.CylinderResidual), 0.2) *
    Step(m.Solidity, p.CylinderSolidity, 0.05) * Step(m.CylinderSideFraction, 0.05, 0.01) *
    Step(m.CylinderCoverage, 0.7, 0.05);
  const double longCylinder = Step(SafeLog(m.CylinderAspect), SafeLog(p.LongCylinderAspect), 0.15);
  const double thin = Step(SafeLog(m.CrossSectionAspect), SafeLog(p.ShellAspect), 0.15);
  const double band = 1 -
    (1 - Step(SafeLog(m.Elongation), SafeLog(p.BandElongation), 0.08)) *
      (1 - Step(SafeLog(m.Slenderness), SafeLog(p.BandSlenderness), 0.15));
  const double ring = Step(m.CurveClosure, p.RingClosure, 0.04) *
    Step(-m.CurvePlanarity, -0.25, 0.04) *
    Step(-SafeLog(m.Slenderness), -SafeLog(p.RingSlenderness), 0.15);
  const double slender = Step(SafeLog(m.Slenderness), SafeLog(p.LongSlenderness), 0.15);
  const double rectangular = Step(m.BoxFaces, p.BoxFaces, 0.02);

  PartTyping t;
  auto& prob = t.Probabilities;
  const double notRevolution = 1 - revolution;
  const double notRectangular = notRevolution * (1 - rectangular);
  const double notShell = notRectangular * (1 - thin);
  const double notRing = notShell * (1 - ring);
  prob[static_cast<int>(PartType::LongTube)] =
    revolution * longCylinder + notRectangular * thin * band + notRing * slender;
  prob[static_cast<int>(PartType::ShortTube)] = revolution * (1 - longCylinder) + notShell * ring;
  prob[static_cast<int>(PartType::Shell)] = notRectangular * thin * (1 - band);
  prob[static_cast<int>(PartType::Box)] = notRevolution * rectangular + notRing * (1 - slender);
  int best = 0;
  for (int k = 1; k < 4; ++k)
  {
    if (prob[k] > prob[best])
    {
      best = k;
    }
  }
  t.Type = static_cast<PartType>(best);
  t.Confidence = std::clamp(prob[best], 0.0, 1.0);
  return t;
}

std::string DescribeMeasures(const ShapeMeasures& m)
{
  char text[400];
  std::snprintf(text, sizeof text,
    "thickness %.3g, cross-section aspect %.3g, slenderness %.3g, closure %.3g, planarity "
    "%.3g, cylinder residual %.3g (side %.2f, coverage %.2f, aspect %.3g), solidity %.3g, "
    "elongation %.3g, flatness %.3g, box faces %.3g",
    m.Thickness, m.CrossSectionAspect, m.Slenderness, m.CurveClosure, m.CurvePlanarity,
    m.CylinderResidual, m.CylinderSideFraction, m.CylinderCoverage, m.CylinderAspect, m.Solidity,
    m.Elongation, m.Flatness, m.BoxFaces);
  return text;
}

} // namespace cw
