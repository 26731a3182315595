#pragma once
// User input echoed in a message, made safe to print: control and non-ASCII bytes escaped (\x1b),
// and cut to a bounded length with the number of bytes left out, so that a binary file or a 2 MB
// header line never floods the terminal.

#include <cstddef>
#include <string>
#include <string_view>

namespace creepdem {

inline std::string excerpt(std::string_view text, std::size_t max_bytes = 80) {
    static constexpr char kHex[] = "0123456789abcdef";
    std::string out;
    const std::size_t shown = text.size() > max_bytes ? max_bytes : text.size();
    for (std::size_t k = 0; k < shown; ++k) {
        const auto c = static_cast<unsigned char>(text[k]);
        if (c >= 0x20 && c < 0x7f) {
            out += static_cast<char>(c);
        } else {
            out += "\\x";
            out += kHex[c >> 4];
            out += kHex[c & 15];
        }
    }
    if (text.size() > shown) out += "... (" + std::to_string(text.size() - shown) + " more bytes)";
    return out;
}

}  // namespace creepdem
