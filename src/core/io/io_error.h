// The typed exception every reader and writer in core/io throws at its boundary, with a message
// meant for the user ("file.lodestone: written by a newer Lodestone (schema 7, this one reads 1)").
#pragma once

#include <stdexcept>
#include <string>

namespace lodestone {

class IoError : public std::runtime_error {
 public:
  enum class Kind { NotFound, NotLodestone, NewerVersion, Corrupt, BadFormat, Write };
  IoError(Kind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

}  // namespace lodestone
