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
train: {batch: 16, lr: 0.0005, weight_decay: 1.0e-05, optimizer: adamw, momentum: 0.9, ce_weight: 0.1,
  bf16: true, seed: 0, eval_every_s: 300.0, checkpoint_every_s: 120.0, eval_poses: 48, lr_schedule: cosine,
  lr_final: 5.0e-05, workers: 0}
step: 5468
train_time_s: 3238.9
commands: [c2f_train_decoder --resume /work/main/runs/riceball_crop.pt --out /work/main/runs/riceball_crop
    --budget-min 30 --lr 5e-4]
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
- step: 3956
  train_time_s: 1780.2
  eval:
  - {level_px: 20, silhouette_iou: 0.9513677811550152, face_iou: 0.8730235079253067}
  - {level_px: 40, silhouette_iou: 0.9604616895874263, face_iou: 0.8926155943471008}
  - {level_px: 80, silhouette_iou: 0.9559021406727829, face_iou: 0.8915026755288578}
  - {level_px: 160, silhouette_iou: 0.9581885799115409, face_iou: 0.891776478592773}
  - {level_px: 320, silhouette_iou: 0.9600218995585871, face_iou: 0.8913654370474738}
- step: 4313
  train_time_s: 2080.8
  eval:
  - {level_px: 20, silhouette_iou: 0.965270684371808, face_iou: 0.9106727450591521}
  - {level_px: 40, silhouette_iou: 0.9616047255722373, face_iou: 0.9046633559330438}
  - {level_px: 80, silhouette_iou: 0.9638546798029557, face_iou: 0.9141347328570613}
  - {level_px: 160, silhouette_iou: 0.9648107384203316, face_iou: 0.91533969678695}
  - {level_px: 320, silhouette_iou: 0.965554931342987, face_iou: 0.9124286097843228}
- step: 4844
  train_time_s: 2380.7
  eval:
  - {level_px: 20, silhouette_iou: 0.9662231320368475, face_iou: 0.9193475487091669}
  - {level_px: 40, silhouette_iou: 0.9707703740401288, face_iou: 0.9272376954730769}
  - {level_px: 80, silhouette_iou: 0.970358910891089, face_iou: 0.9320425867027389}
  - {level_px: 160, silhouette_iou: 0.9706391663316738, face_iou: 0.9298297133906562}
  - {level_px: 320, silhouette_iou: 0.9712348114431336, face_iou: 0.9282353142668824}
- step: 4988
  train_time_s: 2683.1
  eval:
  - {level_px: 20, silhouette_iou: 0.9622448979591837, face_iou: 0.9182562489109445}
  - {level_px: 40, silhouette_iou: 0.9718448999753025, face_iou: 0.9394237140463542}
  - {level_px: 80, silhouette_iou: 0.9723818350324375, face_iou: 0.9399065284054865}
  - {level_px: 160, silhouette_iou: 0.9718566292758946, face_iou: 0.9359049374047853}
  - {level_px: 320, silhouette_iou: 0.9738350361325692, face_iou: 0.9388752136445879}
- step: 5114
  train_time_s: 2984.7
  eval:
  - {level_px: 20, silhouette_iou: 0.9651995905834186, face_iou: 0.9147964557086704}
  - {level_px: 40, silhouette_iou: 0.9723388490985428, face_iou: 0.9401739351818865}
  - {level_px: 80, silhouette_iou: 0.9741464621474517, face_iou: 0.9442400075161373}
  - {level_px: 160, silhouette_iou: 0.9733382764107079, face_iou: 0.940576181387209}
  - {level_px: 320, silhouette_iou: 0.9756999228386175, face_iou: 0.9454335813790348}
- step: 5468
  train_time_s: 3238.9
  eval:
  - {level_px: 20, silhouette_iou: 0.9661885245901639, face_iou: 0.9293800598076143}
  - {level_px: 40, silhouette_iou: 0.97256549678695, face_iou: 0.9402726228008781}
  - {level_px: 80, silhouette_iou: 0.9746255724718406, face_iou: 0.9468672959051079}
  - {level_px: 160, silhouette_iou: 0.9740613068278431, face_iou: 0.9419044941125236}
  - {level_px: 320, silhouette_iou: 0.976267931557621, face_iou: 0.9471049138629901}
