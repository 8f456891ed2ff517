# Named targets, generated from the studies' declarations (mamp.<study>.STUDY, listed in mamp.studies):
#   snakemake fig_2_6        one figure (figures/fig_2_6.{pdf,png,csv}) and what it needs
#   snakemake table_3_scale  one table (tables/table_3_scale.{csv,md}); bench_*: one benchmark
#   snakemake nmpc_pose      every figure, table and benchmark of a study, and its STUDY_EXTRAS
# A study declares a figure or table in its STUDY and the generic rules of common.smk build it: no rule
# file to write. A name a study's own rule file already defines (a benchmark built by its own rule, such as
# nmpc_timing) is that rule. Included after the studies' rule files, which may add to STUDY_EXTRAS.


for _study in all_studies():
    _targets = ([(spec.name, figure_files(spec.name)) for spec in _study.figures]
                + [(spec.name, table_files(spec.name)) for spec in _study.tables + _study.benchmarks])
    for _name, _files in _targets:
        if not workflow.is_rule(_name):

            rule:
                name:
                    _name
                input:
                    _files,

    rule:
        name:
            _study.id
        input:
            study_outputs(_study.id),
            STUDY_EXTRAS[_study.id],


# what `all` and the report build: every output of the tier's studies (all of them unless --config tier=...)
TIER_OUTPUTS = [f for study_id in TIER_STUDIES for f in study_outputs(study_id) + STUDY_EXTRAS[study_id]]
