#!/usr/bin/env bash
# Example Slurm job script for one tribosph run on several nodes (docs/mpi.md).
# Submit:  sbatch scripts/slurm-job.sh configs/paper/reference-432k.toml results/432k
# Re-submitting the same command continues the run from its checkpoint (tribosph run --restart).
# RUN_DIR must be on a file system that every node sees (Lustre, GPFS, BeeGFS): each checkpoint
# and snapshot is one HDF5 file that every rank writes its own rows of through MPI-IO, and a
# restart on any number of ranks reads each rank's rows of it. (On Lustre, striping the
# directory over several targets, `lfs setstripe -c 8 RUN_DIR`, spreads those writes.)
# Sizing: `tribosph model CONFIG --ranks P` (P = nodes x ranks per node) prints the largest
# rank's estimated peak memory; ranks per node x that must fit a node's memory (the run refuses
# to start otherwise, exit 2, naming how many ranks would fit). N_l = 250 fits on one 256 GB
# node, N_l = 100 needs at least 32 ranks on 2 such nodes (bench/comm_model.py projects memory,
# halo and step time for 64-4096 ranks). Fewer ranks per node with more threads each cut the
# node into bigger blocks, with fewer ghosts in all; the halo goes through the node's link.
#SBATCH --job-name=tribosph
#SBATCH --nodes=2
#SBATCH --ntasks-per-node=8        # MPI ranks per node
#SBATCH --cpus-per-task=4          # OpenMP threads per rank
#SBATCH --time=24:00:00
#SBATCH --signal=TERM@300          # SIGTERM 5 min before the limit: checkpoint, then exit
set -euo pipefail
config=${1:?usage: sbatch slurm-job.sh CONFIG RUN_DIR}
dir=${2:?usage: sbatch slurm-job.sh CONFIG RUN_DIR}
bin=${TRIBOSPH:-build/tribosph}
export OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}
export OMP_PLACES=cores OMP_PROC_BIND=close
# Write a checkpoint every 1000 steps besides the one at the end and at the signal.
common=(--set run.threads="$OMP_NUM_THREADS" --set run.checkpoint_every=1000)
if [ -f "$dir/checkpoint.h5" ]; then
  srun --cpu-bind=cores "$bin" run --restart "$dir" "${common[@]}"
else
  srun --cpu-bind=cores "$bin" run "$config" --out "$dir" "${common[@]}"
fi
