#include "command/command.h"
#include "planning/allocator.h"

int main(int argc, char *argv[])
{
    musb::keepFreedMemory();
    return musb::command::run(argc, argv);
}
