// libFuzzer target: the fc2d problem reader on arbitrary bytes. It must either
// return a consistent problem or throw gouge::Error; never crash, hang, read
// out of bounds (AddressSanitizer) or overflow (UndefinedBehaviorSanitizer).
#include <cstdint>
#include <string>

#include "gouge/io/fc2d_problem.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const auto p = gouge::parse_fc2d(text, "fuzz.dat");
        if (p.W.rows() != 2 * p.contacts || p.q.size() != 2 * p.contacts || p.mu.size() != p.contacts) __builtin_trap();
        // and what was read can be written and read back
        const auto back = gouge::parse_fc2d(gouge::format_fc2d(p), "round trip");
        if (back.contacts != p.contacts) __builtin_trap();
    } catch (const gouge::Error&) {
    }
    return 0;
}
