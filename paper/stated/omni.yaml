# Every computed number stated in Sec. 3.1 (abstract, Eq. 3.20, Sec. 3.1.3, Sec. 3.1.4 with the captions of
# Figs 3.1-3.11), each mapped to the claims of paper/claims.yaml that check it. Parameters given by the text
# (the classical gains K = 0.25 I and Lambda = 0.5 I, the amplitudes of Eq. 3.19, the 50-s, 25-s and 10-s
# plot spans, the 120-degree wheel spacing, the coefficients of Eq. 3.17-3.18) are inputs, not results, and
# are left out. The experimental numbers map to not-computational claims. Quotes are verbatim from
# the dissertation's text (its LaTeX included).
- where: Sec. 3.1 (abstract)
  quote: up to a $47.8 \%$ and $45.8 \%$ decrease in the maxi-
  value: 47.8
  unit: '%'
  claims:
  - omni.abstract_reductions
- where: Sec. 3.1 (abstract)
  quote: up to a $47.8 \%$ and $45.8 \%$ decrease in the maxi-
  value: 45.8
  unit: '%'
  claims:
  - omni.abstract_reductions
- where: Sec. 3.1.3, Eq. 3.20
  quote: 5.01 & 0 & 0 & 12.33 & 0 & 0
  value: 5.01
  unit: N/m (K_Hinf row 1, col 1)
  claims:
  - omni.eq_3_20_k_xx
- where: Sec. 3.1.3, Eq. 3.20
  quote: 5.01 & 0 & 0 & 12.33 & 0 & 0
  value: 12.33
  unit: N s/m (K_Hinf row 1, col 4)
  claims:
  - omni.eq_3_20_k_xxd
- where: Sec. 3.1.3, Eq. 3.20
  quote: 0 & 5.01 & 0 & 0 & 12.33 & 0
  value: 5.01
  unit: N/m (K_Hinf row 2, col 2)
  claims:
  - omni.eq_3_20_k_yy
- where: Sec. 3.1.3, Eq. 3.20
  quote: 0 & 5.01 & 0 & 0 & 12.33 & 0
  value: 12.33
  unit: N s/m (K_Hinf row 2, col 5)
  claims:
  - omni.eq_3_20_k_yyd
- where: Sec. 3.1.3, Eq. 3.20
  quote: 0 & 0 & 35.31 & 0 & 0 & 39.54
  value: 35.31
  unit: N m/rad (K_Hinf row 3, col 3)
  claims:
  - omni.eq_3_20_k_pp
- where: Sec. 3.1.3, Eq. 3.20
  quote: 0 & 0 & 35.31 & 0 & 0 & 39.54
  value: 39.54
  unit: N m s/rad (K_Hinf row 3, col 6)
  claims:
  - omni.eq_3_20_k_ppd
- where: Sec. 3.1.3, Eq. 3.20
  quote: 0 & 0 & 35.31 & 0 & 0 & 39.54
  value: 0
  unit: (the 12 entries printed as 0)
  claims:
  - omni.eq_3_20_zero_entries
- where: Sec. 3.1.3, Fig. 3.4
  quote: from 0.62 m for the classical controller to 0.1 m
  value: 0.62
  unit: m
  claims:
  - omni.circle_classical_pose
  - omni.circle_classical_pose@measured
  - omni.hinf_lowers_max_pose_error
- where: Sec. 3.1.3, Fig. 3.4
  quote: from 0.62 m for the classical controller to 0.1 m
  value: 0.1
  unit: m
  claims:
  - omni.circle_hinf_eq_3_20_pose
  - omni.circle_hinf_eq_3_20_pose@measured
  - omni.hinf_lowers_max_pose_error
- where: Sec. 3.1.3, Fig. 3.4
  quote: from $0.27 \mathrm{~m} / \mathrm{s}$ for the classical controller to $0.2 \mathrm{~m} / \mathrm{s}$
  value: 0.27
  unit: m/s
  claims:
  - omni.circle_classical_twist
  - omni.circle_classical_twist@measured
  - omni.circle_hinf_lowers_twist
- where: Sec. 3.1.3, Fig. 3.4
  quote: from $0.27 \mathrm{~m} / \mathrm{s}$ for the classical controller to $0.2 \mathrm{~m} / \mathrm{s}$
  value: 0.2
  unit: m/s
  claims:
  - omni.circle_hinf_eq_3_20_twist
  - omni.circle_hinf_eq_3_20_twist@measured
  - omni.circle_hinf_lowers_twist
- where: Sec. 3.1.3, Fig. 3.6 (the text cites Figs. 3.5a and 3.5b)
  quote: from 0.3 m to 0.1 m
  value: 0.3
  unit: m
  claims:
  - omni.bowtie_classical_pose
  - omni.bowtie_classical_pose@measured
  - omni.hinf_lowers_max_pose_error
- where: Sec. 3.1.3, Fig. 3.6 (the text cites Figs. 3.5a and 3.5b)
  quote: from 0.3 m to 0.1 m
  value: 0.1
  unit: m
  claims:
  - omni.bowtie_hinf_eq_3_20_pose
  - omni.bowtie_hinf_eq_3_20_pose@measured
  - omni.hinf_lowers_max_pose_error
- where: Sec. 3.1.3, Fig. 3.6 (the text cites Figs. 3.5a and 3.5b)
  quote: slightly raises $\|\dot{\mathbf{e}}\|_{2}^{\max }$ from 0.18
  value: 0.18
  unit: m/s
  claims:
  - omni.bowtie_classical_twist
  - omni.bowtie_classical_twist@measured
  - omni.bowtie_hinf_raises_twist
- where: Sec. 3.1.3, Fig. 3.6 (the text cites Figs. 3.5a and 3.5b)
  quote: to $0.22 \mathrm{~m} / \mathrm{s}$
  value: 0.22
  unit: m/s
  claims:
  - omni.bowtie_hinf_eq_3_20_twist
  - omni.bowtie_hinf_eq_3_20_twist@measured
  - omni.bowtie_hinf_raises_twist
- where: Sec. 3.1.4, Fig. 3.9 (experiment)
  quote: from 0.4 m for the classical controller to 0.11 m
  value: 0.4
  unit: m
  claims:
  - omni.experiment_circle
- where: Sec. 3.1.4, Fig. 3.9 (experiment)
  quote: from 0.4 m for the classical controller to 0.11 m
  value: 0.11
  unit: m
  claims:
  - omni.experiment_circle
- where: Sec. 3.1.4, Fig. 3.9 (experiment)
  quote: from $0.24 \mathrm{~m} / \mathrm{s}$ for the classical controller to $0.13 \mathrm{~m} / \mathrm{s}$
  value: 0.24
  unit: m/s
  claims:
  - omni.experiment_circle
- where: Sec. 3.1.4, Fig. 3.9 (experiment)
  quote: from $0.24 \mathrm{~m} / \mathrm{s}$ for the classical controller to $0.13 \mathrm{~m} / \mathrm{s}$
  value: 0.13
  unit: m/s
  claims:
  - omni.experiment_circle
- where: Sec. 3.1.4, Fig. 3.11 (experiment; the text cites Figs. 3.10a and 3.10b)
  quote: from 0.23 m to 0.12 m
  value: 0.23
  unit: m
  claims:
  - omni.experiment_bowtie
- where: Sec. 3.1.4, Fig. 3.11 (experiment; the text cites Figs. 3.10a and 3.10b)
  quote: from 0.23 m to 0.12 m
  value: 0.12
  unit: m
  claims:
  - omni.experiment_bowtie
- where: Sec. 3.1.4, Fig. 3.11 (experiment; the text cites Figs. 3.10a and 3.10b)
  quote: from $0.12 \mathrm{~m} / \mathrm{s}$ to $0.07 \mathrm{~m} / \mathrm{s}$
  value: 0.12
  unit: m/s
  claims:
  - omni.experiment_bowtie
- where: Sec. 3.1.4, Fig. 3.11 (experiment; the text cites Figs. 3.10a and 3.10b)
  quote: from $0.12 \mathrm{~m} / \mathrm{s}$ to $0.07 \mathrm{~m} / \mathrm{s}$
  value: 0.07
  unit: m/s
  claims:
  - omni.experiment_bowtie
