# The container image a PrairieLearn or Autolab job grades in: the packages of
#   sh tools/install-deps.sh grader
# installed, and the grader built at /opt/raylab-grader, where the entrypoint finds it
# (grader/package/common.sh: used when its PACKAGE-ID is the job's), so that a job grades
# in seconds instead of building the grader first (minutes). Build it in the package's
# folder:  docker build -t NAME .
ARG BASE=ubuntu:22.04
FROM ${BASE}
COPY @TREE@ /opt/raylab-grader
RUN sh /opt/raylab-grader/tools/install-deps.sh grader \
 && sh /opt/raylab-grader/grader/package/build_grader.sh /opt/raylab-grader \
 && rm -rf /var/lib/apt/lists/*
# Autolab's Tango runs a job as the user autograde in /home/autograde: it owns the
# grader (whose cache of reference times lives in its build folder).
RUN id autograde >/dev/null 2>&1 || useradd -m autograde; chown -R autograde /opt/raylab-grader
