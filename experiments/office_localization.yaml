# Localizing before acting (issue 26, docs/localization.md): the generated 50 m office, AMCL from
# a uniform belief (5,000 particles), one robot driving a 32 m route. `until_localized` swept:
# `rotate` (as the scenario ships: turn in place until trusted) against acting on the estimate
# from the first tick. 2 x 20 runs of up to 400 simulated seconds, about 15 s on 2 cores.
# Success per run: analysis/localization_success.py on the sweep file (--series) or run files.
name: office_localization
base: ../scenarios/office50_global.yaml
sweep:
  grid:
    robots.solo.localization:
      - {kind: amcl, until_localized: rotate, rotate_speed: 0.8}
      - amcl
seeds: 20
break:
  never_localized: true
  never_finished: true
