// core/trace/scanline_records.h: a recording's scan line records as its timeline keeps
// them, each a head and its value set packed to the layout's numbers (record/records.h),
// read by index or in order and unpacked as each is read: a ScanlineRecord whole, the
// numbers its layout does not carry 0.
#pragma once

#include <cstddef>
#include <iterator>

#include "core/record/records.h"

namespace rs {

// A recording's scan line records, as its timeline keeps them (each a head and its value
// set packed: records.h): read by index or in order, each one unpacked as it is read.
class ScanlineRecords {
public:
    ScanlineRecords(const ScanlineHead* heads, const std::size_t* numbersAt, const std::byte* numbers, std::size_t count)
        : heads_(heads), numbersAt_(numbersAt), numbers_(numbers), count_(count) {}
    std::size_t size() const { return count_; }
    bool empty() const { return count_ == 0; }
    ScanlineRecord operator[](std::size_t i) const { return unpackScanline(heads_[i], numbers_ + numbersAt_[i]); }
    const ScanlineHead& head(std::size_t i) const { return heads_[i]; }  // (its head alone, not unpacked)

    // (An iterator holds what the view holds, so it outlives the view it came from.)
    class iterator {
    public:
        using iterator_category = std::input_iterator_tag;
        using value_type = ScanlineRecord;
        using difference_type = std::ptrdiff_t;
        using reference = ScanlineRecord;
        using pointer = void;
        iterator() = default;
        iterator(const ScanlineHead* heads, const std::size_t* numbersAt, const std::byte* numbers, std::size_t i)
            : heads_(heads), numbersAt_(numbersAt), numbers_(numbers), i_(i) {}
        ScanlineRecord operator*() const { return unpackScanline(heads_[i_], numbers_ + numbersAt_[i_]); }
        iterator& operator++() { return ++i_, *this; }
        iterator operator++(int) { iterator was = *this; ++i_; return was; }
        bool operator==(const iterator& o) const { return i_ == o.i_; }  // (of one timeline)
    private:
        const ScanlineHead* heads_ = nullptr;
        const std::size_t* numbersAt_ = nullptr;
        const std::byte* numbers_ = nullptr;
        std::size_t i_ = 0;
    };
    iterator begin() const { return {heads_, numbersAt_, numbers_, 0}; }
    iterator end() const { return {heads_, numbersAt_, numbers_, count_}; }

private:
    const ScanlineHead* heads_;
    const std::size_t* numbersAt_;
    const std::byte* numbers_;
    std::size_t count_;
};

}  // namespace rs
