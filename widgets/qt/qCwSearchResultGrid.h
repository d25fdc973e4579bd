// The result grid of Cutaway Studio's shape search (Funkhouser et al. 2004, Fig. 2: a page of
// thumbnails, best match first): one icon a result, its model's name under its thumbnail, the
// path and the distance in the tooltip. A Qt widget in the qSlicer*Widget manner: the results
// come in by setResults, the user's choice goes out by signals with the result's rank.
#ifndef qCwSearchResultGrid_h
#define qCwSearchResultGrid_h

#include "cwwidgets_export.h"

#include <QListWidget>

#include <vector>

class CWWIDGETS_EXPORT qCwSearchResultGrid : public QListWidget
{
  Q_OBJECT
public:
  /// A row's rank in the results (int).
  static constexpr int ResultRole = Qt::UserRole + 7;

  /// One result as the grid shows it.
  struct Result
  {
    QString ModelPath; ///< shown as its base name, in full in the tooltip
    QString Thumbnail; ///< an image file; empty: no icon
    double Distance = 0.0;
  };

  explicit qCwSearchResultGrid(QWidget* parent = nullptr);

  /// Replaces the rows, in the order given (the search's ranking).
  void setResults(const std::vector<Result>& results);
  /// The rank of the current row, or -1.
  int currentResult() const;

signals:
  /// A double-click on the result of this rank (open its model).
  void resultActivated(int rank);
  /// The current row changed (-1: none).
  void currentResultChanged(int rank);
};

#endif
