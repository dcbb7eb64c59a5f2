// The marker labels of QTM's `GetParameters 3D` reply (protocols.md 1.4): the i-th <Label>
// of <The_3D> names labelled marker i of every 3D component.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace softafford::qualisys {

/// Reads <The_3D><Label><Name>..</Name></Label>... from the XML text and checks that the
/// count matches <Labels>N</Labels> when present. Only these elements are read; anything
/// else is skipped. The standard entities (&amp; &lt; &gt; &quot; &apos;) are decoded.
/// Bounded: at most `max_labels` labels of at most 256 characters each. Returns the labels
/// in order, or nullopt with `error` set when the XML lacks these elements or breaks a bound.
std::optional<std::vector<std::string>> parse3DLabels(std::string_view xml, std::string& error,
                                                      std::size_t max_labels = 10000);

}  // namespace softafford::qualisys
