decoder:
  product: sandwich
  num_classes: 7
  architecture: crop
  diameter_m: 0.180953
  camera: [640, 480, 615.0, 615.0, 319.5, 239.5]
  levels_px: [20, 40, 80, 160, 320]
  crop_px: [12, 24, 48, 96, 192]
  fill: 0.95
  distance_range_m: [0.36, 0.58]
  channels: [256, 128, 96, 64, 32, 16]
  fc_dim: 512
train: {batch: 16, lr: 0.001, weight_decay: 1.0e-05, optimizer: adamw, momentum: 0.9, ce_weight: 0.1,
  bf16: true, seed: 0, eval_every_s: 600.0, checkpoint_every_s: 120.0, eval_poses: 48, lr_schedule: cosine,
  lr_final: 5.0e-05, workers: 0}
step: 4874
train_time_s: 3567.7
commands: [c2f_train_decoder --product sandwich --out runs/s17/sandwich_crop --budget-min 60 --seed 0
    --threads 1 --eval-every-s 600]
history:
- step: 866
  train_time_s: 599.3
  eval:
  - {level_px: 20, silhouette_iou: 0.9242883101150817, face_iou: 0.84762283808012}
  - {level_px: 40, silhouette_iou: 0.9162583518930958, face_iou: 0.8275119018560736}
  - {level_px: 80, silhouette_iou: 0.9168305808127667, face_iou: 0.8191899943231079}
  - {level_px: 160, silhouette_iou: 0.9177656954319439, face_iou: 0.8155055197560256}
  - {level_px: 320, silhouette_iou: 0.9156622335454124, face_iou: 0.8162876997907728}
- step: 1726
  train_time_s: 1198.6
  eval:
  - {level_px: 20, silhouette_iou: 0.9433051869722557, face_iou: 0.888013756264144}
  - {level_px: 40, silhouette_iou: 0.9424673784104389, face_iou: 0.881834304937613}
  - {level_px: 80, silhouette_iou: 0.9376404287450735, face_iou: 0.870600302376102}
  - {level_px: 160, silhouette_iou: 0.9372630763412992, face_iou: 0.8700974070010461}
  - {level_px: 320, silhouette_iou: 0.9393649658132592, face_iou: 0.8676356700672776}
- step: 2518
  train_time_s: 1798.1
  eval:
  - {level_px: 20, silhouette_iou: 0.9623329283110571, face_iou: 0.9014125386996904}
  - {level_px: 40, silhouette_iou: 0.9565933243526418, face_iou: 0.9113750899731737}
  - {level_px: 80, silhouette_iou: 0.9556992604155052, face_iou: 0.9082463142598312}
  - {level_px: 160, silhouette_iou: 0.9538843297800166, face_iou: 0.9019880237572816}
  - {level_px: 320, silhouette_iou: 0.9570207530676337, face_iou: 0.9048021541711545}
- step: 3316
  train_time_s: 2397.5
  eval:
  - {level_px: 20, silhouette_iou: 0.9712186160440907, face_iou: 0.9316942630859715}
  - {level_px: 40, silhouette_iou: 0.9672699849170437, face_iou: 0.9375522006178062}
  - {level_px: 80, silhouette_iou: 0.9662200202679878, face_iou: 0.9349586492753258}
  - {level_px: 160, silhouette_iou: 0.9647351381785765, face_iou: 0.9279039459396795}
  - {level_px: 320, silhouette_iou: 0.9667513394866915, face_iou: 0.9310049017198431}
- step: 4110
  train_time_s: 2996.8
  eval:
  - {level_px: 20, silhouette_iou: 0.9766728054020871, face_iou: 0.9462446387866668}
  - {level_px: 40, silhouette_iou: 0.9748675246025738, face_iou: 0.9510863113425075}
  - {level_px: 80, silhouette_iou: 0.9750452352231604, face_iou: 0.9513190814823423}
  - {level_px: 160, silhouette_iou: 0.9726399095534201, face_iou: 0.94444769923664}
  - {level_px: 320, silhouette_iou: 0.9764614825325718, face_iou: 0.9495668370065876}
- step: 4874
  train_time_s: 3567.7
  eval:
  - {level_px: 20, silhouette_iou: 0.9742804654011022, face_iou: 0.9494773931539302}
  - {level_px: 40, silhouette_iou: 0.9748865355521936, face_iou: 0.9546817012753762}
  - {level_px: 80, silhouette_iou: 0.9749745982764461, face_iou: 0.9528188306018261}
  - {level_px: 160, silhouette_iou: 0.972628389694951, face_iou: 0.9435939069453481}
  - {level_px: 320, silhouette_iou: 0.9776091081593928, face_iou: 0.95365339892575}
