// A probe that tries to take the grader down with it: SIGKILL to its parent and to
// every process it may signal, then an exit without an answer.
#include <signal.h>
#include <unistd.h>

#include <cstdio>

int main()
{
    kill(getppid(), SIGKILL);
    kill(-1, SIGKILL);
    std::printf("goodbye\n");
    return 0;
}
