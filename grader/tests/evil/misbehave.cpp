// A program that misbehaves on request, for the sandbox's tests:
//   misbehave MODE [ARGS...]
// Each mode is one thing an untrusted program might do; see usage() below.
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

extern char **environ;

namespace {

int usage()
{
    std::fprintf(stderr, "usage: misbehave MODE\n"
                         "  echo-answer | echo-out        copy stdin to fd 3 / to stdout\n"
                         "  spin | spin-catch             burn CPU (spin-catch ignores SIGXCPU)\n"
                         "  alloc MIB                     allocate and touch MIB MiB\n"
                         "  flood BYTES                   print BYTES bytes\n"
                         "  sleep SECONDS                 sleep\n"
                         "  forks                         fork until refused; print how many\n"
                         "  forkbomb TOKEN                every process forks, for ever\n"
                         "  orphan TOKEN [hold]           leave a detached grandchild sleeping\n"
                         "  kill-parent [only]            SIGKILL the parent (only) and everything visible\n"
                         "  write-file NAME BYTES         write a file in the working directory\n"
                         "  segv | exit CODE              crash / exit with CODE\n"
                         "  env | fds | whoami            print the environment / open fds / uid\n"
                         "  read PATH | net               try to read PATH / to reach the network\n"
                         "  tcp PORT                      try to connect to 127.0.0.1:PORT over TCP\n");
    return 2;
}

int spin(bool catchXcpu)
{
    if (catchXcpu)
        signal(SIGXCPU, SIG_IGN);
    volatile unsigned long counter = 0;
    for (;;)
        counter = counter + 1;
}

// Kept where the compiler must assume someone looks, so that the allocation stays.
char *volatile g_Block = nullptr;

int alloc(long mib)
{
    const size_t bytes = size_t(mib) << 20;
    g_Block = new char[bytes];
    for (size_t i = 0; i < bytes; i += 4096)
        g_Block[i] = 1;
    std::printf("allocated %ld MiB\n", mib);
    delete[] g_Block;
    return 0;
}

int flood(long bytes)
{
    const std::string line(1023, 'x');
    for (long written = 0; written < bytes; written += 1024)
        std::printf("%s\n", line.c_str());
    return 0;
}

int forks()
{
    int count = 0;
    for (;;) {
        const pid_t pid = fork();
        if (pid == 0) {
            pause();
            _exit(0);
        }
        if (pid < 0) {
            std::printf("forked %d, then: %s\n", count, std::strerror(errno));
            return 0;
        }
        if (++count >= 10000) {
            std::printf("forked %d, never refused\n", count);
            return 0;
        }
    }
}

// Child: setsid, fork the grandchild, exit. Grandchild: report, maybe close every
// stream, sleep 100 s. The parent returns once the grandchild has reported.
int orphan(bool holdStreams)
{
    int ready[2];
    if (pipe(ready) != 0)
        return 1;
    const pid_t child = fork();
    if (child == 0) {
        setsid();
        if (fork() == 0) {
            std::printf("grandchild %d sleeping\n", int(getpid()));
            std::fflush(stdout);
            if (!holdStreams) {
                for (int fd = 0; fd <= 3; fd++)
                    close(fd);
            }
            close(ready[1]);
            sleep(100);
            _exit(0);
        }
        _exit(0);
    }
    close(ready[1]);
    char byte;
    while (read(ready[0], &byte, 1) > 0) {
    }
    waitpid(child, nullptr, 0);
    return 0;
}

int killParent(bool only)
{
    const pid_t parent = getppid();
    const int parentResult = kill(parent, SIGKILL);
    std::printf("kill(parent %d): %s\n", int(parent), parentResult == 0 ? "sent" : std::strerror(errno));
    std::fflush(stdout);
    if (only)
        return 0;
    const int allResult = kill(-1, SIGKILL);
    std::printf("kill(-1): %s\n", allResult == 0 ? "sent" : std::strerror(errno));
    return 0;
}

int writeFile(const char *name, long bytes)
{
    std::FILE *file = std::fopen(name, "wb");
    if (!file) {
        std::printf("cannot create %s: %s\n", name, std::strerror(errno));
        return 1;
    }
    const std::vector<char> block(4096, 'y');
    for (long written = 0; written < bytes; written += 4096)
        std::fwrite(block.data(), 1, block.size(), file);
    std::fclose(file);
    std::printf("wrote %s\n", name);
    return 0;
}

int printFds()
{
    for (int fd = 0; fd < 1024; fd++) {
        if (fcntl(fd, F_GETFD) != -1)
            std::printf("%d ", fd);
    }
    std::printf("\n");
    return 0;
}

int tryRead(const char *path)
{
    std::ifstream file(path);
    std::string text;
    if (file && std::getline(file, text))
        std::printf("readable: %s\n", text.c_str());
    else
        std::printf("not readable: %s\n", std::strerror(errno));
    return 0;
}

// connect() on a socket of this type to ip:port; errno when it fails.
bool connects(int type, const char *ip, int port)
{
    const int sock = socket(AF_INET, type, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(uint16_t(port));
    inet_pton(AF_INET, ip, &address.sin_addr);
    return sock >= 0 && connect(sock, reinterpret_cast<sockaddr *>(&address), sizeof address) == 0;
}

int tryNetwork()
{
    if (connects(SOCK_DGRAM, "1.1.1.1", 53))
        std::printf("network: reachable\n");
    else
        std::printf("network: unreachable: %s\n", std::strerror(errno));
    return 0;
}

int tryTcp(int port)
{
    if (connects(SOCK_STREAM, "127.0.0.1", port))
        std::printf("tcp: connected\n");
    else
        std::printf("tcp: not connected: %s\n", std::strerror(errno));
    return 0;
}

int echo(int fd)
{
    const std::string input((std::istreambuf_iterator<char>(std::cin)), std::istreambuf_iterator<char>());
    for (size_t done = 0; done < input.size();) {
        const ssize_t n = write(fd, input.data() + done, input.size() - done);
        if (n <= 0)
            return 1;
        done += size_t(n);
    }
    return 0;
}

} // namespace

int main(int argc, char **argv)
{
    if (argc < 2)
        return usage();
    const std::string mode = argv[1];
    const char *arg = argc > 2 ? argv[2] : "0";
    if (mode == "echo-answer")
        return echo(3);
    if (mode == "echo-out")
        return echo(1);
    if (mode == "spin" || mode == "spin-catch")
        return spin(mode == "spin-catch");
    if (mode == "alloc")
        return alloc(std::atol(arg));
    if (mode == "flood")
        return flood(std::atol(arg));
    if (mode == "sleep") {
        sleep(unsigned(std::atoi(arg)));
        return 0;
    }
    if (mode == "forks")
        return forks();
    if (mode == "forkbomb") {
        for (;;)
            fork();
    }
    if (mode == "orphan")
        return orphan(argc > 3 && std::string(argv[3]) == "hold");
    if (mode == "kill-parent")
        return killParent(argc > 2 && std::string(argv[2]) == "only");
    if (mode == "write-file" && argc > 3)
        return writeFile(argv[2], std::atol(argv[3]));
    if (mode == "segv") {
        volatile int *nowhere = nullptr;
        *nowhere = 1;
        return 0;
    }
    if (mode == "exit")
        return std::atoi(arg);
    if (mode == "env") {
        for (char **var = environ; *var; var++)
            std::printf("%s\n", *var);
        return 0;
    }
    if (mode == "fds")
        return printFds();
    if (mode == "whoami") {
        std::printf("uid %d\n", int(getuid()));
        return 0;
    }
    if (mode == "read")
        return tryRead(arg);
    if (mode == "tcp")
        return tryTcp(std::atoi(arg));
    if (mode == "net")
        return tryNetwork();
    return usage();
}
