#pragma once
// The viewer's access token (as Jupyter's): 128 random bits printed in the URL, required on every
// request, compared in constant time so that response times do not leak a prefix.

#include <string>

namespace rubble::app::view {

/// 32 lowercase hex digits from the kernel's random source (getrandom).
std::string newAccessToken();
/// True when `given` equals `token`; the time taken depends on the lengths only.
bool tokenMatches(const std::string& given, const std::string& token);

}  // namespace rubble::app::view
