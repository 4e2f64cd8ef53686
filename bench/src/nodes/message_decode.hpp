#pragma once
// LCM messages decoded so that a malformed one is undecodable, never fatal: the generated
// decoders refuse lengths and counts the message cannot hold (lcm/harden_decoders.cmake), and
// what they may still throw (std::bad_alloc) would, out of LCM's C callback, end the node.
#include <climits>
#include <cstddef>
#include <exception>

namespace swimbench::bench {

template <class Message>
bool decode_message(Message& m, const void* data, std::size_t size) {
  if (size > static_cast<std::size_t>(INT_MAX)) return false;
  try {
    return m.decode(data, 0, static_cast<int>(size)) >= 0;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace swimbench::bench
