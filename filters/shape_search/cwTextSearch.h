// Text search over the words a shape index keeps (Funkhouser et al. 2004, section 7.3: models
// are found by keywords as well as by shape). One ranking for every caller: `cutaway search
// --text`, the combined `--text` + `--query`, and the studio's text search all go through
// ShapeIndex::SearchText, which uses this.
//
// Terms. A text is split into words (KeywordTokens: at anything not a letter or digit, at
// camelCase and letter/digit boundaries), case-folded (ASCII), and each word is reduced to
// its stem by the Snowball English ("Porter2") stemmer of libstemmer (Debian's
// libstemmer-dev), so "Chairs", "chairs" and "chair" are one term.
//
// Ranking: the vector-space model with TF-IDF weights (Salton and Buckley 1988).
//   tf(t, d)  = how often term t occurs in document d (or in the query)
//   idf(t)    = ln(1 + N / max(df(t), 1)), N documents, df(t) of them holding t (smoothed:
//               a term every document holds still counts, ln 2; a term none holds gets the
//               weight of the rarest, so an unmatched query word lowers every score alike)
//   w(t, d)   = tf(t, d) idf(t)
//   score     = cosine of the query's and the document's weight vectors, in [0, 1]; 1 when
//               the document holds the query's terms in the query's proportions.
// A document matches when it holds at least one query term (score > 0).
#ifndef cwTextSearch_h
#define cwTextSearch_h

#include "cwshapesearch_export.h"

#include <cstddef>
#include <string>
#include <unordered_map>
#include <vector>

namespace cw
{

/// The stem of one lower-case word (Snowball English): "chairs" -> "chair", "legs" -> "leg".
/// Numbers come back unchanged. Thread-safe (one stemmer per thread).
CWSHAPESEARCH_EXPORT std::string StemWord(const std::string& word);

/// The terms of a text: KeywordTokens, then StemWord on each, in order, repeats kept.
CWSHAPESEARCH_EXPORT std::vector<std::string> TextTerms(const std::string& text);

struct CWSHAPESEARCH_EXPORT TextMatch
{
  std::size_t Document = 0;
  double Score = 0.0; ///< cosine of the TF-IDF vectors, (0, 1]
};

/// A collection of documents, each a list of terms (repeats are term frequencies).
class CWSHAPESEARCH_EXPORT TextIndex
{
public:
  TextIndex() = default;
  explicit TextIndex(const std::vector<std::vector<std::string>>& documents);

  std::size_t Size() const { return this->Norms_.size(); }
  /// Number of documents holding the term.
  std::size_t DocumentFrequency(const std::string& term) const;
  /// ln(1 + N / max(df, 1)).
  double Idf(const std::string& term) const;

  /// Every document holding at least one of the terms, best first (ties: lower document
  /// index first). No terms: nothing.
  std::vector<TextMatch> Search(const std::vector<std::string>& terms) const;

private:
  struct Posting
  {
    std::size_t Document;
    double Tf;
  };
  std::unordered_map<std::string, std::vector<Posting>> Postings_;
  std::vector<double> Norms_; ///< |w(., d)| per document
};

} // namespace cw

#endif
