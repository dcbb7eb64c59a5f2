#include <algorithm>
#include <stdexcept>

#include "softafford/parameter_schema.hpp"

namespace softafford {

void ParameterSchema::merge(const ParameterSchema& other) {
  auto declared = [this](const std::string& name) {
    return find(name) != nullptr ||
           std::find(extra_keys_.begin(), extra_keys_.end(), name) != extra_keys_.end();
  };
  for (const ParameterSpec& spec : other.specs_)
    if (declared(spec.name()))
      throw std::invalid_argument("ParameterSchema::merge: both schemas declare the key '" +
                                  spec.name() + "'");
  for (const std::string& key : other.extra_keys_)
    if (declared(key))
      throw std::invalid_argument("ParameterSchema::merge: both schemas declare the key '" + key +
                                  "'");
  specs_.insert(specs_.end(), other.specs_.begin(), other.specs_.end());
  extra_keys_.insert(extra_keys_.end(), other.extra_keys_.begin(), other.extra_keys_.end());
}

}  // namespace softafford
