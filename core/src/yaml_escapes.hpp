// yaml-cpp's double-quoted escapes `\N` (U+0085) and `\_` (U+00A0) come out as the single
// bytes 0x85 and 0xA0, which are not UTF-8; every other escape comes out as UTF-8.
#pragma once

#include <string>

namespace softafford::core {

/// `text` with every byte that does not belong to a valid UTF-8 sequence re-encoded as the
/// UTF-8 of the code point of the same value (0x85 -> C2 85, 0xA0 -> C2 A0). The loader checks
/// its input for UTF-8 before parsing (checkText), so such bytes only come from those two
/// escapes; a valid UTF-8 string is returned unchanged.
std::string repairYamlCppEscapes(std::string text);

}  // namespace softafford::core
