decoder:
  product: riceball
  num_classes: 6
  architecture: crop
  diameter_m: 0.106396
  camera: [640, 480, 615.0, 615.0, 319.5, 239.5]
  levels_px: [20, 40, 80, 160, 320]
  crop_px: [8, 16, 32, 64, 128]
  fill: 0.95
  distance_range_m: [0.36, 0.58]
  channels: [256, 128, 96, 64, 32, 16]
  fc_dim: 512
train: {batch: 16, lr: 0.001, weight_decay: 1.0e-05, optimizer: adamw, momentum: 0.9, ce_weight: 0.1,
  bf16: true, seed: 0, eval_every_s: 300.0, checkpoint_every_s: 120.0, eval_poses: 48, lr_schedule: cosine,
  lr_final: 5.0e-05}
step: 3468
train_time_s: 1479.8
history:
- step: 746
  train_time_s: 299.9
  eval:
  - {level_px: 20, silhouette_iou: 0.9381965552178319, face_iou: 0.8278019270881505}
  - {level_px: 40, silhouette_iou: 0.9343742376189315, face_iou: 0.8189945662021383}
  - {level_px: 80, silhouette_iou: 0.9317850194552529, face_iou: 0.8098998678970946}
  - {level_px: 160, silhouette_iou: 0.9337266051419275, face_iou: 0.8123744908645485}
  - {level_px: 320, silhouette_iou: 0.9326280455608358, face_iou: 0.8067472094876607}
- step: 1547
  train_time_s: 601.2
  eval:
  - {level_px: 20, silhouette_iou: 0.9467336683417086, face_iou: 0.8616666756600349}
  - {level_px: 40, silhouette_iou: 0.9507042253521126, face_iou: 0.8548370552897545}
  - {level_px: 80, silhouette_iou: 0.9460129375491204, face_iou: 0.8498411655585544}
  - {level_px: 160, silhouette_iou: 0.944846006428345, face_iou: 0.8451006170128968}
  - {level_px: 320, silhouette_iou: 0.9491952314460309, face_iou: 0.8503161467134193}
- step: 1797
  train_time_s: 901.2
  eval:
  - {level_px: 20, silhouette_iou: 0.9572301425661914, face_iou: 0.9049085376591574}
  - {level_px: 40, silhouette_iou: 0.9627176845719893, face_iou: 0.9114526307942542}
  - {level_px: 80, silhouette_iou: 0.9599461048505634, face_iou: 0.9087878534147004}
  - {level_px: 160, silhouette_iou: 0.9603359133600514, face_iou: 0.9107738731489112}
  - {level_px: 320, silhouette_iou: 0.9636289660207465, face_iou: 0.9106962371371436}
- step: 2679
  train_time_s: 1201.3
  eval:
  - {level_px: 20, silhouette_iou: 0.9631525076765609, face_iou: 0.92366920563138}
  - {level_px: 40, silhouette_iou: 0.9701013096120583, face_iou: 0.9296213016838063}
  - {level_px: 80, silhouette_iou: 0.9690587944664032, face_iou: 0.9320337255612671}
  - {level_px: 160, silhouette_iou: 0.9693145528317314, face_iou: 0.9304050475403314}
  - {level_px: 320, silhouette_iou: 0.9705746016787149, face_iou: 0.9323647451216651}
