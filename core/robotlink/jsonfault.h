#pragma once
// How the robot link's JSON readers (rosbridge frames, received plans) give up: at the first fault,
// thrown inside the reader and caught at its entry point, which turns it into its error text.

#include <QString>

namespace musb::robot::detail {

/// What is wrong, named by the member's path.
struct JsonFault final
{
    QString why;
};

[[noreturn]] inline void reject(const QString &why)
{
    throw JsonFault{why};
}

} // namespace musb::robot::detail
