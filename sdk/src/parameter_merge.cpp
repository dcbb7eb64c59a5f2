#include "softafford/parameter_schema.hpp"

namespace softafford {

void ParameterSchema::merge(const ParameterSchema& other) {
  for (const ParameterSpec& spec : other.specs_)
    if (!find(spec.name())) specs_.push_back(spec);
  for (const std::string& key : other.extra_keys_) extra_keys_.push_back(key);
}

}  // namespace softafford
