#include "qCwStudioClickCuts.h"

#include "qCwStudioController.h"
#include "qCwStudioCutAnimation.h"
#include "qCwStudioCutEditor.h"

#include <algorithm>
#include <cmath>

namespace
{

bool SameCut(const cw::PartCut& a, const cw::PartCut& b)
{
  if (a.Open != b.Open || a.Removed != b.Removed)
  {
    return false;
  }
  const cw::ParameterRange &r = a.Range, &s = b.Range;
  return !a.Open ||
    (r.U0 == s.U0 && r.U1 == s.U1 && r.V0 == s.V0 && r.V1 == s.V1 && r.W0 == s.W0 && r.W1 == s.W1 &&
      a.Phase == b.Phase);
}

} // namespace

qCwStudioClickCuts::qCwStudioClickCuts(
  qCwStudioController* controller, qCwStudioCutEditor* editor, QObject* parent)
  : QObject(parent)
  , Controller(controller)
  , Editor(editor)
  , Animation(new qCwStudioCutAnimation(controller, editor, this))
{
}

cw::CutawayState qCwStudioClickCuts::state() const
{
  cw::CutawayState s;
  for (unsigned int i = 0; i < this->Controller->partCount(); ++i)
  {
    s.Cuts.push_back(this->Editor->cutOf(i));
    s.Cuts.back().Removed = !this->Controller->isPartVisible(i);
  }
  return s;
}

std::map<unsigned int, cw::PartCut> qCwStudioClickCuts::openOrCloseCuts(
  unsigned int part, QString* why) const
{
  std::map<unsigned int, cw::PartCut> out;
  auto fail = [&out, why](const QString& text)
  {
    if (why)
    {
      *why = text;
    }
    return out;
  };
  const unsigned int n = this->Controller->partCount();
  const auto problemPtr = this->Editor->constraints();
  if (!problemPtr || problemPtr->Mappings.size() != n || part >= n)
  {
    return fail(tr("Opening a cut as far as the constraints allow needs the inset constraints "
                   "of this view (View > Inset constraints)"));
  }
  const QString name = this->Controller->partName(part);
  if (!problemPtr->Mappings[part].IsCuttable())
  {
    return fail(tr("%1 cannot be cut (no mapping, or a degenerate one)").arg(name));
  }
  const cw::CutawayState before = this->state();
  const cw::PartCut& now = before.Cuts[part];
  const cw::PartCut target = now.Open ? cw::NarrowestCut(*problemPtr, before, int(part))
                                      : cw::WidestCut(*problemPtr, before, int(part));
  if (!now.Open && !target.Open)
  {
    return fail(tr("%1: nothing of it is seen through the parts in front of it; open them "
                   "first (or use layer mode)")
                  .arg(name));
  }
  if (SameCut(now, target))
  {
    return fail(tr("%1 is kept open by the cuts below it").arg(name));
  }
  cw::CutawayState after = before;
  cw::PropagateInsets(*problemPtr, after, int(part), target);
  for (unsigned int i = 0; i < n; ++i)
  {
    if (!after.Cuts[i].Removed && !before.Cuts[i].Removed && problemPtr->Mappings[i].IsCuttable() &&
      !SameCut(before.Cuts[i], after.Cuts[i]))
    {
      out[i] = after.Cuts[i];
    }
  }
  return out;
}

std::map<unsigned int, cw::PartCut> qCwStudioClickCuts::layersBelowCuts(
  unsigned int part, QString* why) const
{
  std::map<unsigned int, cw::PartCut> out;
  auto fail = [&out, why](const QString& text)
  {
    if (why)
    {
      *why = text;
    }
    return out;
  };
  const unsigned int n = this->Controller->partCount();
  const auto problemPtr = this->Editor->constraints();
  if (!problemPtr || problemPtr->Mappings.size() != n || part >= n ||
    problemPtr->Graph.NumberOfParts() != int(n))
  {
    return fail(tr("Layer mode needs the inset constraints of this view (View > Inset "
                   "constraints)"));
  }
  const cw::InsetProblem& problem = *problemPtr;
  cw::CutawayState s = this->state();
  std::vector<int> below;
  for (int d : problem.Graph.Descendants(int(part)))
  {
    if (!s.Cuts[size_t(d)].Removed && problem.Mappings[size_t(d)].IsCuttable())
    {
      below.push_back(d);
    }
  }
  const QString name = this->Controller->partName(part);
  if (below.empty())
  {
    return fail(tr("Nothing lies below %1 in the occlusion graph of this view").arg(name));
  }
  const bool anyOpen =
    std::any_of(below.begin(), below.end(), [&s](int d) { return s.Cuts[size_t(d)].Open; });
  if (anyOpen)
  {
    for (int d : below)
    {
      if (s.Cuts[size_t(d)].Open)
      {
        out[unsigned(d)] = cw::PartCut{};
      }
    }
    return out;
  }
  // Top down (by occlusion layer, then index): each opens inside the openings above it.
  std::stable_sort(below.begin(), below.end(),
    [&problem](int a, int b)
    { return problem.Graph.Layer[size_t(a)] < problem.Graph.Layer[size_t(b)]; });
  for (int d : below)
  {
    const cw::PartCut cut = cw::WidestCut(problem, s, d);
    if (cut.Open)
    {
      s.Cuts[size_t(d)] = cut;
      out[unsigned(d)] = cut;
    }
  }
  if (out.empty())
  {
    return fail(
      tr("Nothing below %1 is seen through the cuts in front of it; open %1 first").arg(name));
  }
  return out;
}

std::map<unsigned int, cw::PartCut> qCwStudioClickCuts::layersAboveCuts(
  unsigned int part, QString* why) const
{
  std::map<unsigned int, cw::PartCut> out;
  auto fail = [&out, why](const QString& text)
  {
    if (why)
    {
      *why = text;
    }
    return out;
  };
  const unsigned int n = this->Controller->partCount();
  const auto problemPtr = this->Editor->constraints();
  if (!problemPtr || problemPtr->Mappings.size() != n || part >= n ||
    problemPtr->Graph.NumberOfParts() != int(n))
  {
    return fail(tr("Layer mode needs the inset constraints of this view (View > Inset "
                   "constraints)"));
  }
  const cw::InsetProblem& problem = *problemPtr;
  // The surface of every shown part in front of part, along the rays that reach part.
  std::map<int, std::vector<Eigen::Vector3d>> front;
  for (const cw::ViewRay& ray : problem.Rays)
  {
    double depth = -1;
    for (const cw::RayHit& h : ray.Hits)
    {
      if (h.Part == int(part))
      {
        depth = h.T;
        break;
      }
    }
    for (const cw::RayHit& h : ray.Hits)
    {
      if (depth >= 0 && h.T < depth && h.Part != int(part) &&
        this->Controller->isPartVisible(unsigned(h.Part)))
      {
        front[h.Part].push_back(h.Point);
      }
    }
  }
  const cw::CutawayState before = this->state();
  std::vector<int> above;
  for (int q : problem.Graph.Ancestors(int(part)))
  {
    if (front.count(q) && problem.Mappings[size_t(q)].IsCuttable() &&
      !before.Cuts[size_t(q)].Removed)
    {
      above.push_back(q);
    }
  }
  const QString name = this->Controller->partName(part);
  if (above.empty())
  {
    return fail(tr("Nothing above %1 covers it in this view").arg(name));
  }
  bool clear = true;
  for (int q : above)
  {
    for (const Eigen::Vector3d& p : front[q])
    {
      clear = clear && problem.Mappings[size_t(q)].Contains(before.Cuts[size_t(q)], p);
    }
  }
  // From the top layer down. Opening: each layer's up-propagation grows the layers above it
  // until they clear its opening by its inset (terraces); bottom up, the down-propagation of
  // each upper layer's smaller opening would shrink the ones below it closed again. Closing:
  // each layer's down-propagation closes what it held open below it.
  // Closing takes every layer above the part, not only those in front of it along the rays:
  // the opening's up-propagation also opened layers above those (terraces), and the second
  // click must give back the cuts of before the first.
  if (clear)
  {
    above.clear();
    for (int q : problem.Graph.Ancestors(int(part)))
    {
      if (problem.Mappings[size_t(q)].IsCuttable() && !before.Cuts[size_t(q)].Removed)
      {
        above.push_back(q);
      }
    }
  }
  std::stable_sort(above.begin(), above.end(),
    [&problem](int a, int b)
    { return problem.Graph.Layer[size_t(a)] < problem.Graph.Layer[size_t(b)]; });
  cw::CutawayState s = before;
  for (int q : above)
  {
    const cw::PartMapping& m = problem.Mappings[size_t(q)];
    cw::PartCut cut = s.Cuts[size_t(q)];
    if (clear)
    {
      cut = cw::PartCut{};
    }
    else
    {
      const cw::PartCut need =
        cw::EnclosingCut(m, front[q], m.InsetAmount(problem.Parameters.InsetFraction));
      if (!cut.Open)
      {
        cut = need;
      }
      else if (need.Open)
      {
        cw::ParameterRange& r = cut.Range;
        r.U0 = std::min(r.U0, need.Range.U0);
        r.U1 = std::max(r.U1, need.Range.U1);
        r.V0 = std::min(r.V0, need.Range.V0);
        r.V1 = std::max(r.V1, need.Range.V1);
        r.W0 = std::min(r.W0, need.Range.W0);
        r.W1 = std::max(r.W1, need.Range.W1);
        if (m.IsTube() && std::abs(need.Phase - cut.Phase) > 1e-12)
        {
          cut = need; // ranges from different phases do not combine; the new one holds
        }
      }
    }
    cw::PropagateInsets(problem, s, q, cut);
  }
  for (unsigned int i = 0; i < n; ++i)
  {
    if (!before.Cuts[i].Removed && !s.Cuts[i].Removed && problem.Mappings[i].IsCuttable() &&
      !SameCut(before.Cuts[i], s.Cuts[i]))
    {
      out[i] = s.Cuts[i];
    }
  }
  if (out.empty())
  {
    return fail(tr("The layers above %1: nothing changes").arg(name));
  }
  return out;
}

bool qCwStudioClickCuts::toggleLayersAbove(unsigned int part)
{
  QString why;
  const auto cuts = this->layersAboveCuts(part, &why);
  if (cuts.empty())
  {
    emit this->message(why);
    return false;
  }
  const bool opening =
    std::any_of(cuts.begin(), cuts.end(), [](const auto& c) { return c.second.Open; });
  const QString name = this->Controller->partName(part);
  return this->start(
    opening ? tr("Open the layers above %1").arg(name) : tr("Close the layers above %1").arg(name),
    cuts);
}

bool qCwStudioClickCuts::openOrClose(unsigned int part)
{
  QString why;
  const bool opening = !this->Editor->cutOf(part).Open;
  const auto cuts = this->openOrCloseCuts(part, &why);
  if (cuts.empty())
  {
    emit this->message(why);
    return false;
  }
  const QString name = this->Controller->partName(part);
  return this->start(opening ? tr("Open cut of %1 as far as the constraints allow").arg(name)
                             : tr("Close cut of %1 as far as the constraints allow").arg(name),
    cuts);
}

bool qCwStudioClickCuts::toggleLayersBelow(unsigned int part)
{
  QString why;
  const auto cuts = this->layersBelowCuts(part, &why);
  if (cuts.empty())
  {
    emit this->message(why);
    return false;
  }
  const bool opening =
    std::any_of(cuts.begin(), cuts.end(), [](const auto& c) { return c.second.Open; });
  const QString name = this->Controller->partName(part);
  return this->start(
    opening ? tr("Open the layers below %1").arg(name) : tr("Close the layers below %1").arg(name),
    cuts);
}

bool qCwStudioClickCuts::isAnimating() const
{
  return this->Animation->isRunning();
}

bool qCwStudioClickCuts::start(const QString& text, const std::map<unsigned int, cw::PartCut>& cuts)
{
  if (this->Animation->isRunning())
  {
    this->Animation->finishNow(); // a click during the previous animation: that one lands first
  }
  this->Text = text;
  this->To = cuts;
  if (this->AnimationMs <= 0)
  {
    return this->apply();
  }
  std::map<unsigned int, cw::PartCut> from;
  for (const auto& [i, cut] : cuts)
  {
    from[i] = this->Editor->cutOf(i);
  }
  this->Animation->start(from, cuts, this->AnimationMs, [this]() { this->apply(); });
  return true;
}

bool qCwStudioClickCuts::apply()
{
  qCwStudioDocument doc = this->Controller->document();
  for (const auto& [i, cut] : this->To)
  {
    this->Editor->setCut(doc.Pipeline.Steps, i, cut);
  }
  this->To.clear();
  bool ok = false;
  if (doc.Pipeline.Steps == this->Controller->pipeline().Steps)
  {
    this->Controller->endPreview();
  }
  else
  {
    ok = this->Editor->commitCuts(this->Text, doc); // exact cuts on the worker
    if (!ok)
    {
      this->Controller->endPreview();
    }
  }
  emit this->message(ok ? this->Text : tr("%1: nothing changed").arg(this->Text));
  emit this->finished(ok);
  return ok;
}
