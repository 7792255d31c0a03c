#include "core/indexing.hpp"

namespace ttlsim {
// The indexing is constexpr; these checks make a mistake in the tables a compile error.
static_assert(distant(Mosa::m12) == Mosa::m21 && distant(Mosa::m31) == Mosa::m13);
static_assert(adjacent(Mosa::m12) == Mosa::m13 && adjacent(Mosa::m32) == Mosa::m31);
static_assert(is_left(Mosa::m12) && is_left(Mosa::m23) && is_left(Mosa::m31));
static_assert(!is_left(Mosa::m13) && !is_left(Mosa::m21) && !is_left(Mosa::m32));
static_assert(mosa_on(2, 0) == Mosa::m23 && mosa_on(2, 1) == Mosa::m21);
static_assert(paper_index_from_file_index(3) == index(Mosa::m13));
}  // namespace ttlsim
