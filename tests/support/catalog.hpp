// The project's case catalog (reference/cases), loaded once for all tests.
#pragma once
#include "reference/catalog.hpp"

namespace sixdof::test {

inline const reference::Catalog& catalog() {
  static const reference::Catalog c = reference::Catalog::load(SIXDOF_TEST_CASES_DIR);
  return c;
}

}  // namespace sixdof::test
