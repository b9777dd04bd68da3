#pragma once
// Exceptions thrown at the engine boundary. Each names what was wrong so the command layer
// can report it and choose an exit code without parsing messages.
#include <stdexcept>
#include <string>

namespace hypan::engine {

// An argument outside its physical domain (M <= 1, gamma <= 1, ...). `field` names it.
class InputError : public std::invalid_argument {
 public:
  InputError(std::string field, const std::string& message)
      : std::invalid_argument(message), field_(std::move(field)) {}
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

// No attached conical shock exists at this Mach number and half-angle.
class DetachedShockError : public std::runtime_error {
 public:
  DetachedShockError(const std::string& message, double detachment_half_angle_rad)
      : std::runtime_error(message), detachment_half_angle_rad_(detachment_half_angle_rad) {}
  double detachment_half_angle_rad() const { return detachment_half_angle_rad_; }

 private:
  double detachment_half_angle_rad_;
};

// A numerical procedure failed to converge (should not happen for valid input; a bug report).
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hypan::engine

namespace hypan::engine {

// A problem too large for the memory limit, refused before its allocations: the estimate and the
// limit in bytes.
class ResourceLimitError : public std::runtime_error {
 public:
  ResourceLimitError(const std::string& message, double needed_bytes, double limit_bytes)
      : std::runtime_error(message), needed_bytes_(needed_bytes), limit_bytes_(limit_bytes) {}
  double needed_bytes() const { return needed_bytes_; }
  double limit_bytes() const { return limit_bytes_; }

 private:
  double needed_bytes_, limit_bytes_;
};

// A panel or cone lies outside the free-stream Mach cone, where linear theory has no solution.
class SuperinclinedError : public std::runtime_error {
 public:
  SuperinclinedError(const std::string& message, double admissible_mach)
      : std::runtime_error(message), admissible_mach_(admissible_mach) {}
  double admissible_mach() const { return admissible_mach_; }

 private:
  double admissible_mach_;
};

}  // namespace hypan::engine
