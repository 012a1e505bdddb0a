#include "term_order.hpp"

#include <algorithm>

namespace gaigen {

namespace {

std::vector<Term> positive_first(const Poly& p) {
  std::vector<Term> terms(p.begin(), p.end());
  auto first = std::find_if(terms.begin(), terms.end(), [](const Term& t) { return Rational(0) < t.second; });
  if (first != terms.end()) std::rotate(terms.begin(), first, first + 1);
  return terms;
}

// How well `t` in `lane1` lines up with `lead` in `lane0` at one position.
int match(const Term& lead, const Term& t, bool first, const std::function<Coordinate(int)>& where) {
  auto negative = [](const Term& x) { return x.second < Rational(0); };
  int score = negative(lead) == negative(t) ? 2 : 0;
  if (lead.first.size() == t.first.size()) ++score;
  if ((negative(lead) ? -lead.second : lead.second) == (negative(t) ? -t.second : t.second)) ++score;
  for (size_t k = 0; k < std::min(lead.first.size(), t.first.size()); ++k) {
    int a = lead.first[k], b = t.first[k];
    Coordinate la = where(a), lb = where(b);
    if (a == b || (la.argument >= 0 && la.argument == lb.argument && lb.slot == la.slot + 1)) score += 2;
  }
  if (first && negative(t)) score -= 3;
  return score;
}

}  // namespace

std::vector<std::vector<Term>> order_terms(const std::vector<Poly>& fields,
                                           const std::function<Coordinate(int)>& where) {
  std::vector<std::vector<Term>> out;
  for (size_t i = 0; i < fields.size(); ++i) {
    if (i % 2 == 0) {
      out.push_back(positive_first(fields[i]));
      continue;
    }
    const std::vector<Term>& lead = out[i - 1];
    std::vector<Term> rest(fields[i].begin(), fields[i].end()), lane;
    for (size_t k = 0; k < lead.size() && !rest.empty(); ++k) {
      auto best = rest.begin();
      int best_score = match(lead[k], *best, k == 0, where);
      for (auto it = rest.begin() + 1; it != rest.end(); ++it)
        if (int s = match(lead[k], *it, k == 0, where); s > best_score) best = it, best_score = s;
      lane.push_back(*best);
      rest.erase(best);
    }
    lane.insert(lane.end(), rest.begin(), rest.end());
    out.push_back(std::move(lane));
  }
  return out;
}

}  // namespace gaigen
