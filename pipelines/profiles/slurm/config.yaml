# Snakemake 7 profile: every stage job of pipelines/Snakefile is submitted with sbatch.
#   snakemake -s pipelines/Snakefile --profile pipelines/profiles/slurm \
#       --config cohort=COHORT.csv out=OUT bin=/path/to/valvesph/bin threads=8
# Adjust partition/account with --cluster-config-free extra flags in `cluster:` below.
cluster: "sbatch --parsable --job-name=vsph-{rule}-{wildcards.case} --cpus-per-task={threads} --mem={resources.mem_mb} --time={resources.runtime} --output=slurm-vsph-%j.out"
cluster-cancel: scancel
jobs: 100
latency-wait: 60
keep-going: true
rerun-incomplete: true
printshellcmds: true
default-resources:
  - mem_mb=8000
  - runtime=240
