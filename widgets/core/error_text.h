#pragma once
// The GUI's words for the libraries' errors: an Error with a code is said in the user's language
// (tr() templates here, one per vision::ErrorCode, the error's args filling %1, %2, ...); one
// without a code keeps its English message.
#include <QString>

#include "vision/core/result.h"

namespace sv::widgets {

QString ErrorText(const vision::Error& error);

template <typename T>
QString ErrorText(const vision::Result<T>& result) {
  return ErrorText(result.failure());
}

}  // namespace sv::widgets
