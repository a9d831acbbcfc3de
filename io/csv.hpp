// CSV text shared by every table sixdof writes or reads: RFC 4180 field
// quoting, record splitting that honours quotes, and the shortest text of a
// double that reads back to the same value.
#pragma once
#include <string>
#include <vector>

namespace sixdof::io {

// `s` as one CSV field: unchanged unless it holds ',', '"' or LF, else in
// double quotes with every '"' doubled.
std::string csv_field(const std::string& s);

// The fields of one CSV record (no line end; a trailing CR is dropped):
// quoted fields may hold ',' and doubled '"'.
std::vector<std::string> split_csv_record(const std::string& line);

// std::to_chars' shortest round-trip form: strtod() gives back the same
// double, including -0, subnormals, "inf" and "nan". Callers that print
// non-finite values differently test for them first.
std::string shortest_number(double v);
void append_shortest_number(std::string& out, double v);

}  // namespace sixdof::io
