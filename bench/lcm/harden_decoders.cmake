# Run after lcm-gen on its C++ headers (cmake -DDIR=.../swimbench_lcm -P harden_decoders.cmake). LCM 1.3.1's
# generated C++ decoders trust the lengths and counts a message carries: a string length of
# INT_MIN overflows (undefined behaviour) and one of 0 or less, or a negative count, resizes to
# about 2^64; a count beyond the message's bytes allocates what was claimed before the missing
# bytes are noticed (a forged 2 GB image in a 100-byte datagram). Each decoder here refuses such
# a message (returns -1, as for any malformed one) before it reads or allocates: a string needs
# at least its terminator, an array of N elements at least N bytes.
file(GLOB headers ${DIR}/*.hpp)
foreach(header ${headers})
  file(READ ${header} text)
  string(FIND "${text}" "::_decodeNoHash(const void" begin)
  string(FIND "${text}" "::_getEncodedSizeNoHash() const" end)
  if(begin LESS 0 OR end LESS begin)
    message(FATAL_ERROR "${header}: not the layout of lcm-gen 1.3.1's C++ (no decoder found)")
  endif()
  math(EXPR length "${end} - ${begin}")
  string(SUBSTRING "${text}" 0 ${begin} head)
  string(SUBSTRING "${text}" ${begin} ${length} decoder)
  string(SUBSTRING "${text}" ${end} -1 tail)
  string(REGEX REPLACE "if\\(__([a-z0-9_]+)_len__ > maxlen - pos\\) return -1;"
         "if(__\\1_len__ < 1 || __\\1_len__ > maxlen - pos) return -1;" decoder "${decoder}")
  string(REGEX REPLACE "if\\(this->([a-z0-9_]+)\\) {"
         "if(this->\\1 > maxlen - pos) return -1;\n    if(this->\\1) {" decoder "${decoder}")
  string(REGEX REPLACE "this->([][a-z0-9_]+)\\.resize\\(this->([a-z0-9_]+)\\);"
         "if(this->\\2 < 0) return -1;\n    this->\\1.resize(this->\\2);" decoder "${decoder}")
  file(WRITE ${header} "${head}${decoder}${tail}")
endforeach()
