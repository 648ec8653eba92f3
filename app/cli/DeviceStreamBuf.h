// SPDX-License-Identifier: MIT
#pragma once
// A std::streambuf that writes into a QIODevice (an io::SafeFile), so core::CsvWriter —
// which speaks std::ostream to stay Qt-free — can stream a long trace without holding it in
// memory. Qt has no such adapter.
#include <QIODevice>

#include <array>
#include <streambuf>

namespace hsmc::app {

class DeviceStreamBuf final : public std::streambuf {
public:
    explicit DeviceStreamBuf(QIODevice& device) : device_(device) { setp(buf_.data(), buf_.data() + buf_.size()); }
    ~DeviceStreamBuf() override { sync(); }
    /// False once a write to the device has failed.
    [[nodiscard]] bool good() const { return good_; }

protected:
    int_type overflow(int_type ch) override
    {
        if (!flushBuffer()) return traits_type::eof();
        if (!traits_type::eq_int_type(ch, traits_type::eof())) {
            *pptr() = traits_type::to_char_type(ch);
            pbump(1);
        }
        return traits_type::not_eof(ch);
    }
    int sync() override { return flushBuffer() ? 0 : -1; }

private:
    bool flushBuffer()
    {
        const auto n = pptr() - pbase();
        if (n > 0 && device_.write(pbase(), n) != n) good_ = false;
        setp(buf_.data(), buf_.data() + buf_.size());
        return good_;
    }
    QIODevice& device_;
    std::array<char, 1 << 16> buf_{};
    bool good_ = true;
};

}  // namespace hsmc::app
