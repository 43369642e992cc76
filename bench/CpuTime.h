// Processor time, which unlike the wall clock does not count the time other programs
// on a shared machine take the processor away.
#pragma once

#include <time.h>

// Seconds of processor time used by the calling thread.
inline double threadSeconds()
{
    timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// Seconds of processor time used by all threads of the process.
inline double processSeconds()
{
    timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}
