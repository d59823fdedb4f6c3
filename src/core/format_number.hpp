// Numbers in messages: the shortest text that reads back as the same double ("0.3", not
// "0.29999999999999999"), so an error shows exactly the value the user wrote.
#pragma once

#include <string>

namespace mp {

// Shortest round-trip digits, in full when that takes at most 20 characters ("0.0001",
// "1000000000000"), else with an exponent ("1e-300"); "inf", "-inf" and "nan" when not finite.
std::string format_number(double x);

} // namespace mp
