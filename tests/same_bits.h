// Two records' numbers compared bit for bit (a float's -0 and +0 differ, a NaN equals
// itself): the tests that hold two paths to the same records use it.
#pragma once

#include <cstring>

namespace rs {

template <class T>
bool sameBits(const T& a, const T& b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

}  // namespace rs
