#include "coordinator/algorithms/pareto.h"

#include <algorithm>
#include <limits>

namespace sprung::coordinator {

bool ParetoDominates(const std::vector<double>& a, const std::vector<double>& b) {
  bool strictly_better = false;
  for (size_t j = 0; j < a.size(); ++j) {
    if (a[j] > b[j]) return false;
    if (a[j] < b[j]) strictly_better = true;
  }
  return strictly_better;
}

bool ConstrainedDominates(const Individual& a, const Individual& b) {
  if (!a.ok) return false;
  if (!b.ok) return true;
  const bool a_feasible = a.total_violation <= 0.0;
  const bool b_feasible = b.total_violation <= 0.0;
  if (a_feasible != b_feasible) return a_feasible;
  if (!a_feasible) return a.total_violation < b.total_violation;
  return ParetoDominates(a.objectives, b.objectives);
}

std::vector<std::vector<int>> NonDominatedSort(const std::vector<Individual>& population) {
  const int n = static_cast<int>(population.size());
  std::vector<std::vector<int>> dominated(n);  // indices each member dominates
  std::vector<int> dominator_count(n, 0);
  for (int p = 0; p < n; ++p) {
    for (int q = p + 1; q < n; ++q) {
      if (ConstrainedDominates(population[p], population[q])) {
        dominated[p].push_back(q);
        ++dominator_count[q];
      } else if (ConstrainedDominates(population[q], population[p])) {
        dominated[q].push_back(p);
        ++dominator_count[p];
      }
    }
  }
  std::vector<std::vector<int>> fronts;
  std::vector<int> current;
  for (int p = 0; p < n; ++p) {
    if (dominator_count[p] == 0) current.push_back(p);
  }
  while (!current.empty()) {
    std::vector<int> next;
    for (int p : current) {
      for (int q : dominated[p]) {
        if (--dominator_count[q] == 0) next.push_back(q);
      }
    }
    // Peeling order depends on who dominated whom; sorting makes each front a set.
    std::sort(next.begin(), next.end());
    fronts.push_back(std::move(current));
    current = std::move(next);
  }
  return fronts;
}

std::vector<double> CrowdingDistance(const std::vector<Individual>& population,
                                     const std::vector<int>& front) {
  const int size = static_cast<int>(front.size());
  std::vector<double> distance(size, 0.0);
  if (size == 0) return distance;
  // Failed members sit in the last front on their own (they dominate no one and are
  // dominated by every success), so a front is either all successes or all failures.
  if (!population[front[0]].ok) return distance;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const size_t num_objectives = population[front[0]].objectives.size();
  std::vector<int> order(size);
  for (size_t m = 0; m < num_objectives; ++m) {
    for (int i = 0; i < size; ++i) order[i] = i;
    // Ties broken by position so the order, and so the distances, are unique.
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      const double fa = population[front[a]].objectives[m];
      const double fb = population[front[b]].objectives[m];
      return fa < fb || (fa == fb && a < b);
    });
    const double lo = population[front[order.front()]].objectives[m];
    const double hi = population[front[order.back()]].objectives[m];
    distance[order.front()] = kInf;
    distance[order.back()] = kInf;
    if (!(hi > lo)) continue;
    for (int i = 1; i + 1 < size; ++i) {
      const double gap = population[front[order[i + 1]]].objectives[m] -
                         population[front[order[i - 1]]].objectives[m];
      distance[order[i]] += gap / (hi - lo);
    }
  }
  return distance;
}

RankAndCrowding ComputeRankAndCrowding(const std::vector<Individual>& population) {
  RankAndCrowding out;
  out.rank.assign(population.size(), 0);
  out.crowding.assign(population.size(), 0.0);
  const std::vector<std::vector<int>> fronts = NonDominatedSort(population);
  for (size_t f = 0; f < fronts.size(); ++f) {
    const std::vector<double> d = CrowdingDistance(population, fronts[f]);
    for (size_t i = 0; i < fronts[f].size(); ++i) {
      out.rank[fronts[f][i]] = static_cast<int>(f);
      out.crowding[fronts[f][i]] = d[i];
    }
  }
  return out;
}

std::vector<std::vector<double>> NonDominated(const std::vector<std::vector<double>>& points) {
  std::vector<std::vector<double>> out;
  for (size_t i = 0; i < points.size(); ++i) {
    bool dominated = false;
    for (size_t j = 0; j < points.size() && !dominated; ++j) {
      dominated = j != i && ParetoDominates(points[j], points[i]);
    }
    if (!dominated) out.push_back(points[i]);
  }
  return out;
}

std::vector<FrontMember> NonDominatedFront(const std::vector<Individual>& feasible) {
  std::vector<FrontMember> front;
  if (feasible.empty()) return front;
  const std::vector<std::vector<int>> fronts = NonDominatedSort(feasible);
  for (int i : fronts.front()) {
    const Individual& ind = feasible[i];
    front.push_back(FrontMember{ind.id, ind.x, ind.objectives, ind.violations});
  }
  std::sort(front.begin(), front.end(),
            [](const FrontMember& a, const FrontMember& b) { return a.id < b.id; });
  return front;
}

}  // namespace sprung::coordinator
