#!/usr/bin/env bash
# A designer suite on a Slurm cluster (docs/parallel.md): one MPI rank per task, each rank doing
# whole runs on its cpus-per-task OpenMP threads; rank 0 hands out the runs and writes every file.
# Submit from the repository root, after building (./setup.sh build, or cmake with MPI found):
#
#   sbatch benchmarks/cluster/suite.sbatch
#
# If the job is killed (time limit, pre-emption), submit the same command again: finished runs
# are kept, the suite resumes, and the tables end up the same as an uninterrupted run's.
#
# What to change:
#  - --nodes, --ntasks-per-node: ranks in all. A suite gains nothing beyond one rank per pending
#    run (the default suite has 148 runs; results/scaling/README.md models the efficiency).
#  - --cpus-per-task and THREADS: threads per rank (2 gives ~95 % efficiency per rank here).
#  - --time: the default suite is ~30 CPU-hours at today's evaluation speed (420 evaluations of
#    ~0.5 s per run); divide by ranks x threads x efficiency, and add margin.
#  - --partition / --account: your site's names (uncomment below).
#  - SUITE, OUT: the suite file and the output folder (on a file system every node sees).
#  - the module line, if your site provides Open MPI as a module rather than the Debian package.
#SBATCH --job-name=ismc-suite
#SBATCH --nodes=2
#SBATCH --ntasks-per-node=8
#SBATCH --cpus-per-task=2
#SBATCH --time=04:00:00
#SBATCH --output=ismc-suite-%j.log
##SBATCH --partition=compute
##SBATCH --account=myproject
set -euo pipefail

SUITE=${SUITE:-benchmarks/suites/default.yaml}
OUT=${OUT:-results/suites/default}
THREADS=${THREADS:-${SLURM_CPUS_PER_TASK:-1}}
ISMC=${ISMC:-build/release/experiments/ismc}

# module load openmpi   # if your site uses modules

export OMP_NUM_THREADS="$THREADS"
export OMP_PROC_BIND=close OMP_PLACES=cores
# srun starts the ranks (Slurm's PMIx or PMI2 plugin: `srun --mpi=list` names them; if srun
# cannot start Open MPI ranks at your site, use: mpirun "$ISMC" bench suite ...)
srun --cpus-per-task="$THREADS" "$ISMC" bench suite --suite "$SUITE" --out "$OUT" \
  --threads "$THREADS" --no-plots
# the figures: once, on one process, after the runs
"$ISMC" bench suite --suite "$SUITE" --out "$OUT" --max-runs 0
