// The "C" locale, for code whose text or parsing must not follow the host's
// setlocale() or uselocale(): strerror, and the messages qhull prints.
#pragma once

#include <locale.h>

namespace fcg {

// One C locale for the process ((locale_t)0 if it could not be made).
locale_t c_locale();

// This thread in the C locale while it lives (uselocale is per thread).
class ScopedCLocale {
public:
    ScopedCLocale() : before_(c_locale() ? uselocale(c_locale()) : static_cast<locale_t>(0)) {}
    ~ScopedCLocale() {
        if (before_) uselocale(before_);
    }
    ScopedCLocale(const ScopedCLocale &) = delete;
    ScopedCLocale &operator=(const ScopedCLocale &) = delete;

private:
    locale_t before_;
};

}  // namespace fcg
