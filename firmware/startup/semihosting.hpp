// firmware/startup/semihosting.hpp: the program's output and exit through Arm semihosting
// (bkpt 0xab on M-profile; QEMU with -semihosting-config enable=on), and small integer and hex
// formatting into a line buffer: no printf, no heap, no iostream.
#pragma once

#include <cstddef>
#include <cstdint>

namespace firmware {

// Semihosting operations (Arm, "Semihosting for AArch32 and AArch64", v2.0)
inline constexpr int sys_write0 = 0x04;         // r1: a NUL-terminated string
inline constexpr int sys_exit = 0x18;           // r1: a reason code (32-bit: no status)
inline constexpr int sys_exit_extended = 0x20;  // r1: {reason, status}
inline constexpr std::uint32_t adp_stopped_application_exit = 0x20026;

inline int semihost(int operation, const void* argument) {
  register int r0 __asm__("r0") = operation;
  register const void* r1 __asm__("r1") = argument;
  __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

inline void write(const char* text) { semihost(sys_write0, text); }

/** Ends the program: QEMU exits with `status` (SYS_EXIT_EXTENDED, which QEMU takes from 32-bit
 *  guests too); if that returns, SYS_EXIT, then a spin. */
[[noreturn]] inline void exit(int status) {
  const std::uint32_t block[2] = {adp_stopped_application_exit, std::uint32_t(status)};
  semihost(sys_exit_extended, block);
  semihost(sys_exit, reinterpret_cast<const void*>(std::uintptr_t(status == 0 ? adp_stopped_application_exit : 0x20023)));
  for (;;) {
  }
}

/** A line of text built in a fixed buffer (it truncates rather than overflows), written with
 *  one SYS_WRITE0. */
class line {
 public:
  line& operator<<(const char* s) {
    while (*s) put(*s++);
    return *this;
  }
  line& operator<<(char c) {
    put(c);
    return *this;
  }
  /** Decimal */
  line& operator<<(std::uint32_t n) {
    char digits[10];
    int count = 0;
    do {
      digits[count++] = char('0' + n % 10);
      n /= 10;
    } while (n);
    while (count) put(digits[--count]);
    return *this;
  }
  line& operator<<(int n) {
    if (n < 0) {
      put('-');
      return *this << std::uint32_t(0u - std::uint32_t(n));
    }
    return *this << std::uint32_t(n);
  }
  line& operator<<(unsigned n) { return *this << std::uint32_t(n); }
  /** 0x and `digits` hex digits */
  line& hex(std::uint64_t n, int digits) {
    put('0');
    put('x');
    for (int i = digits - 1; i >= 0; --i) put("0123456789abcdef"[(n >> (4 * i)) & 15]);
    return *this;
  }
  void flush() {
    buffer_[size_] = '\0';
    write(buffer_);
    size_ = 0;
  }
  void end() {
    put('\n');
    flush();
  }

 private:
  void put(char c) {
    if (size_ + 1 < sizeof buffer_) buffer_[size_++] = c;
  }
  char buffer_[200];
  std::size_t size_ = 0;
};

}  // namespace firmware
