// Diagnoses as text: one message table per language (Messages.cpp), keyed by Kind, and the
// way each kind of value is written in that language.
#pragma once

#include <string>

#include "Diagnosis.h"
#include "core/Language.h"

namespace hidden {

// The whole text of d in lang: its pattern with the values filled in, then its hints, each
// after a space (none after a Japanese full stop). "" for a correct answer.
std::string messageText(const Diagnosis &d, Lang lang);

// A value as the messages write it in lang.
std::string written(const Value &value, Lang lang);

// The pattern of kind in lang, nullptr when that language's table has none (for tests).
const char *messagePattern(Kind kind, Lang lang);

} // namespace hidden
