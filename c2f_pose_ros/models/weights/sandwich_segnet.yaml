segnet:
  product: sandwich
  num_classes: 7
  input_px: 96
  channels: [16, 32, 64, 96]
  convs_per_stage: 2
  roi_margin: 0.2
train: {batch: 16, lr: 0.001, lr_final: 5.0e-05, lr_schedule: cosine, weight_decay: 0.0001, dice_weight: 0.5,
  fg_weight: 5.0, pool_size: 384, refresh_per_step: 2, bf16: false, full_view_prob: 0.3, look_prob: 0.8,
  seed: 0, eval_every_s: 600.0, checkpoint_every_s: 120.0, eval_frames: 32}
step: 6881
train_time_s: 4356.3
commands: [c2f_train_segmenter --product sandwich --out /work/main/runs/seg/sandwich_segnet --input-px
    96 --budget-min 21 --eval-every-s 300 --threads 2, c2f_train_segmenter --resume /work/main/runs/seg/sandwich_segnet.pt
    --out /work/main/runs/seg/sandwich_segnet --budget-min 52 --lr 1e-3 --eval-every-s 600 --threads 1]
history:
- step: 645
  train_time_s: 300.0
  eval:
    mean_surface_iou: 0.15690893632444136
    per_class: {front: 0.07405331643842293, back: 0.14245629252874129, bottom: 0.23068162225562594, left: 0.11927624055013442,
      right: 0.374932033619611, flap: 5.411255411255411e-05}
    silhouette_iou: 0.36609303019255623
- step: 1470
  train_time_s: 600.1
  eval:
    mean_surface_iou: 0.2456923767436375
    per_class: {front: 0.15662560283865165, back: 0.23816603757022473, bottom: 0.4114913250885366, left: 0.1953057673412705,
      right: 0.3564946979229605, flap: 0.1160708297001811}
    silhouette_iou: 0.4803939066981872
- step: 2272
  train_time_s: 900.3
  eval:
    mean_surface_iou: 0.2833237346542607
    per_class: {front: 0.2150258212476695, back: 0.22435286177693597, bottom: 0.32753806902970106, left: 0.3208814518029696,
      right: 0.43226670998132055, flap: 0.17987749408696707}
    silhouette_iou: 0.4814149975111338
- step: 3057
  train_time_s: 1200.2
  eval:
    mean_surface_iou: 0.2864805797881388
    per_class: {front: 0.14586564232258886, back: 0.23791355467079617, bottom: 0.4044021071867059, left: 0.32091568204024995,
      right: 0.4324973850039544, flap: 0.17728910750453744}
    silhouette_iou: 0.4712007744778395
- step: 3179
  train_time_s: 1253.0
  eval:
    mean_surface_iou: 0.27661523865385307
    per_class: {front: 0.09175666329733469, back: 0.26459041061535304, bottom: 0.3831740109858191, left: 0.34941637669030523,
      right: 0.3937048769189738, flap: 0.17704909341533243}
    silhouette_iou: 0.452421193030674
- step: 3830
  train_time_s: 1852.7
  eval:
    mean_surface_iou: 0.3091872748969441
    per_class: {front: 0.4219888864833658, back: 0.25926550129340753, bottom: 0.41907344717302264, left: 0.28188858121744026,
      right: 0.3663596689819944, flap: 0.10654756423243393}
    silhouette_iou: 0.5009197008476932
- step: 4368
  train_time_s: 2453.4
  eval:
    mean_surface_iou: 0.25016721208858944
    per_class: {front: 0.22178351946078106, back: 0.2506746279477214, bottom: 0.3709509475964502, left: 0.14246540217522916,
      right: 0.39002882222592383, flap: 0.12509995312543085}
    silhouette_iou: 0.4444491467487906
- step: 4881
  train_time_s: 3054.0
  eval:
    mean_surface_iou: 0.291393076128651
    per_class: {front: 0.2712197923757658, back: 0.2728656023140013, bottom: 0.3926577891610504, left: 0.2961574444429379,
      right: 0.3734628657827173, flap: 0.14199496269543316}
    silhouette_iou: 0.48739120937237723
- step: 5799
  train_time_s: 3653.8
  eval:
    mean_surface_iou: 0.32310713449071327
    per_class: {front: 0.32796742015191727, back: 0.31338761185408015, bottom: 0.3856544740919478, left: 0.2897597011123376,
      right: 0.4651533882659202, flap: 0.15672021146807646}
    silhouette_iou: 0.49479595846908636
- step: 6724
  train_time_s: 4253.9
  eval:
    mean_surface_iou: 0.29455938922863245
    per_class: {front: 0.2615818797861931, back: 0.2859406368051808, bottom: 0.378344475745981, left: 0.26839159165547594,
      right: 0.43849305749648, flap: 0.13460469388248375}
    silhouette_iou: 0.48220921448502024
- step: 6881
  train_time_s: 4356.3
  eval:
    mean_surface_iou: 0.3024681161821909
    per_class: {front: 0.33637995305812507, back: 0.27676729045111714, bottom: 0.38974581870023295, left: 0.2711493617328173,
      right: 0.40536576780930406, flap: 0.13540050534154882}
    silhouette_iou: 0.48881900064288225
