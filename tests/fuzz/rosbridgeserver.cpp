// Fuzzes the robot side of the rosbridge link (SPEC §11): any frame parses to a message or to an
// error (answered with a status op), a parsed message builds a frame that parses to the same op,
// and a /musb/plan is read against the default home as robot-sim does (ReceivedPlan::read).

#include "fuzzsupport.h"

#include "model/floor.h"
#include "robotlink/receivedplan.h"
#include "robotlink/rosbridgemessage.h"

using namespace musb;
using namespace musb::robot;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static const Floor floor(fuzz::defaultHome().home);
    const ParseResult parsed = parseRosbridgeFrame(fuzz::bytesOf(data, size));
    if (!parsed.ok()) {
        fuzz::require(!parsed.error.isEmpty(), "a refused frame says why");
        fuzz::require(!toFrame(makeStatus(QStringLiteral("error"), parsed.error, parsed.id)).isEmpty(),
                      "the error reply builds");
        return 0;
    }
    const RosbridgeMessage &message = *parsed.message;
    const ParseResult again = parseRosbridgeFrame(toFrame(message));
    fuzz::require(again.ok() && again.message->op == message.op, "a parsed message builds a frame that parses");
    if (const auto *plan = std::get_if<PlanMessage>(&message.payload)) {
        QString error;
        const auto received = ReceivedPlan::read(plan->planId, plan->plan, fuzz::defaultHome().home, floor, &error);
        fuzz::require(received.has_value() || !error.isEmpty(), "a refused plan says why");
        if (received)
            for (Seconds t : {received->start, received->deadline, received->start - 1, received->deadline + 1})
                (void)received->stepAt(t);
    }
    return 0;
}
