// The correctness check the suite does not have: a solution's results on the
// suite's own seeded inputs (the first `shown` of its 10000), printed so that
// another solution's can be compared with them (scripts/ga-benchmark.sh runs
// this for Gaigen and GATL; bench/ga-benchmark/report.py compares). Built
// like the suite's programs, with its macros (GABM_MODEL, GABM_OPERATION, the
// grades) and the solution's adapter headers. A result X is printed as its
// scalar products with every basis blade, <X B>_0 for B = e_i ^ e_j ^ ...
// (made by the solution's own MakeBlade): linear in X and, for the suite's
// nondegenerate metrics, zero only where X is, so two libraries' values
// agree exactly when their results do, whatever their storage.
#include <cstdio>
#include <tuple>
#include <type_traits>
#include <utility>

#include "Macros.hpp"
#include "Types.hpp"
#include <SpecializedAlgebra.hpp>
#include "Utils.hpp"

#if !defined(GABM_LEFT_GRADE)  // the unary operations' and the algorithm's programs
#define GABM_LEFT_GRADE 0
#define GABM_RIGHT_GRADE 0
#define GABM_CHECK_UNARY_OR_ALGORITHM
#endif

#define GABM_DEFINE_BINARY_OPERATION(OPERATION, LHS_ARG, RHS_ARG) \
  template <class L, class R>                                     \
  decltype(auto) check_##OPERATION(L const& LHS_ARG, R const& RHS_ARG)
#define GABM_DEFINE_UNARY_OPERATION(OPERATION, ARG) \
  template <class T>                                \
  decltype(auto) check_##OPERATION(T const& ARG)
#define GABM_DEFINE_ALGORITHM_INVERSE_KINEMATICS(A1, A2, A3, A4, A5)                                         \
  decltype(auto) check_InverseKinematics(gabm::real_t A1, gabm::real_t A2, gabm::real_t A3, gabm::real_t A4, \
                                         gabm::real_t A5)

#include <SpecializedBinaryOperations.hpp>
#if GABM_CHECK_OPERATION(UnaryOperations)
#include <SpecializedUnaryOperations.hpp>
#elif GABM_CHECK_OPERATION(AlgorithmInverseKinematics)
#include <SpecializedAlgorithmInverseKinematics.hpp>
#endif

namespace {

constexpr int shown = 20;

// <X B>_0 for every basis blade B, grade by grade, in the order of the
// combinations of basis vectors (the same in every solution).
template <int Grade>
void print_probes(const auto& x) {
  if constexpr (Grade <= GABM_N_DIMENSIONS) {
    int pick[GABM_N_DIMENSIONS + 1];
    for (int i = 0; i < Grade; ++i) pick[i] = i;
    while (true) {
      gabm::factors_list_t factors;
      for (int i = 0; i < Grade; ++i) {
        gabm::vector_coords_t v{};
        v[pick[i]] = 1;
        factors.push_back(v);
      }
      const auto blade = MakeBlade<Grade>(1, factors);
      if constexpr (std::is_arithmetic_v<std::decay_t<decltype(x)>>)
        std::printf(" %.17g", double(check_ScalarProduct(MakeBlade<0>(x, {}), blade)));
      else
        std::printf(" %.17g", double(check_ScalarProduct(x, blade)));
      int i = Grade - 1;
      while (i >= 0 && pick[i] == GABM_N_DIMENSIONS - Grade + i) --i;
      if (i < 0) break;
      ++pick[i];
      for (int j = i + 1; j < Grade; ++j) pick[j] = pick[j - 1] + 1;
    }
    print_probes<Grade + 1>(x);
  }
}

void print(const char* operation, const char* grades, int index, const auto& x) {
  std::printf("%s %s %d", operation, grades, index);
  print_probes<0>(x);
  std::printf("\n");
}

// The operations on the suite's blades (the invertible ones come apart).
#define GAIGEN_BINARY_OPERATIONS(X) \
  X(Addition);                      \
  X(CommutatorProduct);             \
  X(DotProduct);                    \
  X(GeometricProduct);              \
  X(HestenesInnerProduct);          \
  X(LeftContraction);               \
  X(OuterProduct);                  \
  X(RegressiveProduct);             \
  X(RightContraction);              \
  X(ScalarProduct);                 \
  X(Subtraction);
#define GAIGEN_UNARY_OPERATIONS(X) \
  X(CliffordConjugation);          \
  X(Dualization);                  \
  X(GradeInvolution);              \
  X(Reversion);                    \
  X(SquaredReverseNorm);           \
  X(UnaryMinus);                   \
  X(UnaryPlus);                    \
  X(Undualization);

#define GABM_STRINGIZE_(x) #x
#define GABM_STRINGIZE(x) GABM_STRINGIZE_(x)

#if GABM_CHECK_OPERATION(BinaryOperations)
GABM_DECLARE_RANDOM_BLADES(GABM_LEFT_GRADE, left_random_blades)
GABM_DECLARE_RANDOM_BLADES(GABM_RIGHT_GRADE, right_random_blades)
GABM_DECLARE_RANDOM_INVERTIBLE_BLADES(GABM_RIGHT_GRADE, right_random_invertible_blades)
void run() {
  const char* g = GABM_STRINGIZE(GABM_LEFT_GRADE) "," GABM_STRINGIZE(GABM_RIGHT_GRADE);
  for (int i = 0; i < shown; ++i) {
    const auto& a = left_random_blades[i];
    const auto& b = right_random_blades[i];
    const auto& c = right_random_invertible_blades[i];
#define GAIGEN_CHECK(OPERATION) print(#OPERATION, g, i, check_##OPERATION(a, b))
    GAIGEN_BINARY_OPERATIONS(GAIGEN_CHECK);
#undef GAIGEN_CHECK
    print("InverseGeometricProduct", g, i, check_InverseGeometricProduct(a, c));
  }
}
#elif GABM_CHECK_OPERATION(UnaryOperations)
GABM_DECLARE_RANDOM_BLADES(GABM_GRADE, random_blades)
GABM_DECLARE_RANDOM_INVERTIBLE_BLADES(GABM_GRADE, random_invertible_blades)
void run() {
  const char* g = GABM_STRINGIZE(GABM_GRADE);
  for (int i = 0; i < shown; ++i) {
    const auto& a = random_blades[i];
    const auto& c = random_invertible_blades[i];
#define GAIGEN_CHECK(OPERATION) print(#OPERATION, g, i, check_##OPERATION(a))
    GAIGEN_UNARY_OPERATIONS(GAIGEN_CHECK);
#undef GAIGEN_CHECK
    print("Inversion", g, i, check_Inversion(c));
    print("Normalization", g, i, check_Normalization(c));
  }
}
#else
GABM_DECLARE_RANDOM_ANGLES(random_angles1)
GABM_DECLARE_RANDOM_ANGLES(random_angles2)
GABM_DECLARE_RANDOM_ANGLES(random_angles3)
GABM_DECLARE_RANDOM_ANGLES(random_angles4)
GABM_DECLARE_RANDOM_ANGLES(random_angles5)
void run() {
  static const char* names[] = {"R1", "R2", "R3", "T2", "R4", "Rg", "Jg_f"};
  for (int i = 0; i < shown; ++i) {
    const auto results = check_InverseKinematics(random_angles1[i], random_angles2[i], random_angles3[i],
                                                 random_angles4[i], random_angles5[i]);
    std::apply(
        [&](const auto&... x) {
          int k = 0;
          (print("InverseKinematics", names[k++], i, x), ...);
        },
        results);
  }
}
#endif

}  // namespace

int main() {
  gabm::InitializeRandomEntries();
  run();
}
