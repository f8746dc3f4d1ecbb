// A small identification spec for multi-process tests: the quarter car (the corner of the sports
// car TOPSIS paper, docs/references.md, 004, ks 29300 N/m, cs 3000 N s/m) whose truth carries a
// progressive bump stop (gap 12 mm, k 4e7 N/m^2, exponent 2) the nominal model lacks, as an inline
// synthetic record (5 s at 100 Hz, 1 % noise; fit 0-3 s, validation 3-5 s), with a short global
// search (2 islands x 6 x 2 generations), 25 iterations and at most one effect: a few hundred
// evaluations, about 10 s on two workers.
#ifndef SPRUNG_TESTS_SUPPORT_RELIABILITY_IDENTIFICATION_SPECS_H_
#define SPRUNG_TESTS_SUPPORT_RELIABILITY_IDENTIFICATION_SPECS_H_

#include "sprung/v1/identification.pb.h"

namespace sprung::testing {

v1::IdentificationSpec BumpStopIdentificationSpec();

}  // namespace sprung::testing

#endif  // SPRUNG_TESTS_SUPPORT_RELIABILITY_IDENTIFICATION_SPECS_H_
