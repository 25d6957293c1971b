#include "command/command.h"

int main(int argc, char *argv[])
{
    return musb::command::run(argc, argv);
}
