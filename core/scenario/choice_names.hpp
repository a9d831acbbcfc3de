// The names of a named choice's values, "a | b | c", for help and error
// texts: from the value table itself, so that the list cannot drift.
#pragma once
#include <string>

namespace sixdof {

template <class Values, class Name>
std::string choice_names(const Values& values, Name name) {
  std::string out;
  for (const auto& v : values) out += (out.empty() ? "" : " | ") + std::string(name(v));
  return out;
}

}  // namespace sixdof
