# The one-change diagnosis runs of the adaptive RSAC (issue 17), as data: docs/diagnosis.md reads them from here.
# Each run is a folder under results/diagnostics/<run>/<point> (the sweep's protocol at the bar's points), made by
#   repro eval random-motion --controller rsac_prev_action_adaptive --checkpoint DIR --max-speed 1.0 --episodes 10 \
#     --delay S --loss P --noise M --out results/diagnostics/<run>/<point>
# `seed`: the shipped seed it starts from or is compared with. Adding a run is one entry here (and its folder).
points:
  paper:
    axis: delay_s
    value: 0.1
    delay_s: 0.1
    loss: 0.0
    noise_m: 0.005
  delay0.3:
    axis: delay_s
    value: 0.3
    delay_s: 0.3
    loss: 0.0
    noise_m: 0.005
  delay0.5:
    axis: delay_s
    value: 0.5
    delay_s: 0.5
    loss: 0.0
    noise_m: 0.005
  loss0.3:
    axis: packet_loss
    value: 0.3
    delay_s: 0.1
    loss: 0.3
    noise_m: 0.005
  loss0.5:
    axis: packet_loss
    value: 0.5
    delay_s: 0.1
    loss: 0.5
    noise_m: 0.005
  noise0.03:
    axis: noise_m
    value: 0.03
    delay_s: 0.1
    loss: 0.0
    noise_m: 0.03
  noise0.05:
    axis: noise_m
    value: 0.05
    delay_s: 0.1
    loss: 0.0
    noise_m: 0.05
budget:
  adaptive_600k:
    what: budget 600k env steps
    seed: 0
  adaptive_600k_seed1:
    what: budget 600k env steps
    seed: 1
  adaptive_600k_seed2:
    what: budget 600k env steps
    seed: 2
  adaptive_1m:
    what: budget 1M env steps
    seed: 0
  adaptive_1m_final:
    what: budget 1M env steps, its last checkpoint (not the selected best)
    seed: 0
  adaptive_nocaps:
    what: no CAPS terms (300k)
    seed: 0
  adaptive_caps01:
    what: a tenth of the CAPS weights (300k)
    seed: 0
split:
  adaptive_sensing:
    what: only the sensing randomised (delay, loss, noise)
    seed: 0
  adaptive_geometry:
    what: only the leader speed, slot and plant randomised
    seed: 0
  adaptive_noslot:
    what: all but the slot randomised
    seed: 0
  adaptive_noslot_seed1:
    what: all but the slot randomised
    seed: 1
  adaptive_nominal_env:
    what: nothing randomised (the nominal env, CAPS kept)
    seed: 0
next:
  adaptive_hidden128:
    what: twice the width (hidden 128)
    seed: 0
  adaptive_noslot:
    what: all but the slot randomised
    seed: 0
  adaptive_noslot_caps01:
    what: all but the slot randomised, a tenth of the CAPS weights
    seed: 0
inputs:  # issue 26 item 2: what the observer-PID has, given to the actor (configs/ablations/rsac_prev_action_adaptive_slot*.yaml)
  adaptive_slot:
    what: its slot as an actor input
    seed: 0
  adaptive_slot_velocity:
    what: its slot and the observer's slot velocity as actor inputs
    seed: 0
