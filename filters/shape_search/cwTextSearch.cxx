#include "cwTextSearch.h"

#include "cwShapeSearchModel.h"

#include <libstemmer.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>

namespace cw
{

namespace
{

struct StemmerDeleter
{
  void operator()(sb_stemmer* s) const { sb_stemmer_delete(s); }
};

// A Snowball stemmer keeps its state in the object: one per thread.
sb_stemmer* ThreadStemmer()
{
  thread_local std::unique_ptr<sb_stemmer, StemmerDeleter> stemmer(
    sb_stemmer_new("english", "UTF_8"));
  if (!stemmer)
  {
    throw std::runtime_error("libstemmer: cannot create the English stemmer (out of memory)");
  }
  return stemmer.get();
}

} // namespace

std::string StemWord(const std::string& word)
{
  if (word.empty())
  {
    return word;
  }
  sb_stemmer* s = ThreadStemmer();
  const sb_symbol* stem = sb_stemmer_stem(
    s, reinterpret_cast<const sb_symbol*>(word.data()), static_cast<int>(word.size()));
  if (!stem)
  {
    throw std::runtime_error("libstemmer: out of memory stemming '" + word + "'");
  }
  return std::string(
    reinterpret_cast<const char*>(stem), static_cast<std::size_t>(sb_stemmer_length(s)));
}

std::vector<std::string> TextTerms(const std::string& text)
{
  std::vector<std::string> terms = KeywordTokens(text);
  for (auto& t : terms)
  {
    t = StemWord(t);
  }
  return terms;
}

TextIndex::TextIndex(const std::vector<std::vector<std::string>>& documents)
{
  const std::size_t N = documents.size();
  for (std::size_t d = 0; d < N; ++d)
  {
    std::map<std::string, double> tf;
    for (const auto& t : documents[d])
    {
      tf[t] += 1.0;
    }
    for (const auto& [term, count] : tf)
    {
      this->Postings_[term].push_back({ d, count });
    }
  }
  this->Norms_.assign(N, 0.0);
  for (const auto& [term, postings] : this->Postings_)
  {
    const double idf = this->Idf(term);
    for (const auto& p : postings)
    {
      this->Norms_[p.Document] += p.Tf * idf * p.Tf * idf;
    }
  }
  for (auto& n : this->Norms_)
  {
    n = std::sqrt(n);
  }
}

std::size_t TextIndex::DocumentFrequency(const std::string& term) const
{
  const auto it = this->Postings_.find(term);
  return it == this->Postings_.end() ? 0 : it->second.size();
}

double TextIndex::Idf(const std::string& term) const
{
  const double N = static_cast<double>(this->Size());
  const double df = static_cast<double>(std::max<std::size_t>(1, this->DocumentFrequency(term)));
  return std::log(1.0 + N / df);
}

std::vector<TextMatch> TextIndex::Search(const std::vector<std::string>& terms) const
{
  std::map<std::string, double> tf;
  for (const auto& t : terms)
  {
    tf[t] += 1.0;
  }
  double queryNorm = 0.0;
  std::vector<double> dot(this->Size(), 0.0);
  for (const auto& [term, count] : tf)
  {
    const double idf = this->Idf(term);
    queryNorm += count * idf * count * idf;
    const auto it = this->Postings_.find(term);
    if (it == this->Postings_.end())
    {
      continue;
    }
    for (const auto& p : it->second)
    {
      dot[p.Document] += count * idf * p.Tf * idf;
    }
  }
  queryNorm = std::sqrt(queryNorm);
  std::vector<TextMatch> matches;
  for (std::size_t d = 0; d < dot.size(); ++d)
  {
    if (dot[d] > 0.0)
    {
      matches.push_back({ d, std::min(1.0, dot[d] / (queryNorm * this->Norms_[d])) });
    }
  }
  std::stable_sort(matches.begin(), matches.end(),
    [](const TextMatch& a, const TextMatch& b) { return a.Score > b.Score; });
  return matches;
}

} // namespace cw
