segnet:
  product: sandwich
  num_classes: 7
  architecture: lite0
  input_px: 128
  channels: [96, 64, 48, 32, 16]
  convs_per_stage: 2
  roi_margin: 0.2
train: {batch: 16, lr: 0.0002, lr_final: 5.0e-05, lr_schedule: cosine, weight_decay: 0.0001, dice_weight: 0.5,
  fg_weight: 5.0, pool_size: 384, refresh_per_step: 2, bf16: true, full_view_prob: 0.3, border_prob: 0.3,
  look_prob: 0.8, shapes_prob: 0.5, gamma_prob: 0.5, face_shade_prob: 0.0, seed: 0, eval_every_s: 1500.0,
  checkpoint_every_s: 120.0, eval_frames: 32, ema_decay: 0.999}
step: 68535
train_time_s: 43769.8
commands: [c2f_train_segmenter --product sandwich --out runs/s20/sandwich_lite --architecture lite0 --budget-min
    45 --seed 0 --threads 1 --eval-every-s 600, c2f_train_segmenter --resume runs/s20/sandwich_lite.pt
    --out runs/s21/sandwich_r --budget-min 45 --lr 3e-4 --threads 1 --eval-every-s 600, c2f_train_segmenter
    --resume c2f_pose_ros/models/weights/sandwich_segnet.pt --out runs/s23/sandwich_sh --budget-min 35
    --lr 2e-4 --threads 1 --eval-every-s 600, c2f_train_segmenter --resume c2f_pose_ros/models/weights/sandwich_segnet.pt
    --out runs/s30seg/sandwich_ft --budget-min 40 --lr 2e-4 --threads 1 --eval-every-s 600, c2f_train_segmenter
    --resume runs/s30seg/sandwich_ft.pt --out runs/s31seg/sandwich_ft2 --budget-min 70 --lr 2e-4 --threads
    1 --eval-every-s 900, c2f_train_segmenter --resume runs/s31seg/sandwich_ft2.pt --out runs/s32seg/sandwich_ema
    --budget-min 80 --lr 2e-4 --threads 1 --eval-every-s 900 --ema-decay 0.9995, c2f_train_segmenter --resume
    runs/s32seg/sandwich_ema.pt --out runs/s33seg/sandwich_ema2 --budget-min 90 --lr 2e-4 --threads 1
    --eval-every-s 900 --ema-decay 0.9995, c2f_train_segmenter --resume runs/s33seg/sandwich_ema2.pt --out
    runs/s35seg/sandwich_128 --input-px 128 --budget-min 70 --lr 2e-4 --threads 1 --eval-every-s 900 --ema-decay
    0.999, c2f_train_segmenter --resume runs/s35seg/sandwich_128.pt --out runs/s36seg/sandwich_more --budget-min
    80 --lr 2e-4 --threads 1 --eval-every-s 1200 --ema-decay 0.999, c2f_train_segmenter --resume c2f_pose_ros/models/weights/sandwich_segnet.pt
    --out runs/s38seg/sandwich_bv --budget-min 100 --lr 2e-4 --threads 1 --eval-every-s 1500 --ema-decay
    0.999 --border-prob 0.3 --full-view-prob 0.3, c2f_train_segmenter --product sandwich --resume runs/s38seg/sandwich_bv.pt
    --out runs/s40seg/sandwich_bv --budget-min 100 --lr 2e-4 --threads 1 --eval-every-s 1500 --ema-decay
    0.999 --border-prob 0.3 --full-view-prob 0.3]
history:
- step: 771
  train_time_s: 599.9
  eval:
    mean_surface_iou: 0.263508459811741
    per_class: {front: 0.3158409110223506, back: 0.1937066571296053, bottom: 0.14646962150007217, left: 0.27547019020725666,
      right: 0.523654882279135, flap: 0.12590849673202614}
    silhouette_iou: 0.3088789146964392
- step: 1556
  train_time_s: 1199.4
  eval:
    mean_surface_iou: 0.3217825546038339
    per_class: {front: 0.31968922206225486, back: 0.28204627055825804, bottom: 0.3132566072240078, left: 0.3544757384691003,
      right: 0.5022852569137437, flap: 0.15894223239563882}
    silhouette_iou: 0.42741586073500965
- step: 2425
  train_time_s: 1798.9
  eval:
    mean_surface_iou: 0.44530072923536324
    per_class: {front: 0.49776746122940013, back: 0.43295009246925237, bottom: 0.456084062233919, left: 0.4129859532552311,
      right: 0.6360527276953216, flap: 0.2359640785290551}
    silhouette_iou: 0.5868481447579629
- step: 3298
  train_time_s: 2398.8
  eval:
    mean_surface_iou: 0.4666533678960414
    per_class: {front: 0.5444871996230564, back: 0.39788653226410853, bottom: 0.5073549435681527, left: 0.5111851653653118,
      right: 0.5969936309749022, flap: 0.2420127355807168}
    silhouette_iou: 0.6318778771134852
- step: 3772
  train_time_s: 2687.7
  eval:
    mean_surface_iou: 0.5368666809425612
    per_class: {front: 0.5627685446337692, back: 0.49244409270290795, bottom: 0.5397296538446111, left: 0.5845099801039728,
      right: 0.685998889351659, flap: 0.3557489250184464}
    silhouette_iou: 0.6670100115234197
- step: 4784
  train_time_s: 3287.7
  eval:
    mean_surface_iou: 0.4694019401064242
    per_class: {front: 0.535828293324761, back: 0.39123573237420634, bottom: 0.4060764130845959, left: 0.5513995907883854,
      right: 0.6317402762461918, flap: 0.3001313348204048}
    silhouette_iou: 0.5819084033849701
- step: 5913
  train_time_s: 3887.7
  eval:
    mean_surface_iou: 0.46743658732584353
    per_class: {front: 0.5451763858891289, back: 0.41486467134469424, bottom: 0.4381130146879097, left: 0.4341400608311097,
      right: 0.6564920578688854, flap: 0.31583333333333335}
    silhouette_iou: 0.6069620887149996
- step: 6803
  train_time_s: 4487.1
  eval:
    mean_surface_iou: 0.5112048379845548
    per_class: {front: 0.5472635617845848, back: 0.5404053698341669, bottom: 0.5296835723791217, left: 0.46130663733230926,
      right: 0.686638627713377, flap: 0.3019312588637691}
    silhouette_iou: 0.6241989077206931
- step: 7643
  train_time_s: 5086.9
  eval:
    mean_surface_iou: 0.48842611180687195
    per_class: {front: 0.49450459652706846, back: 0.49761021755944707, bottom: 0.4159274084001956, left: 0.6151269132708557,
      right: 0.6281104511157489, flap: 0.2792770839679155}
    silhouette_iou: 0.576205588869048
- step: 8054
  train_time_s: 5376.5
  eval:
    mean_surface_iou: 0.5163165386327168
    per_class: {front: 0.5013926609200592, back: 0.4877924170522986, bottom: 0.42717097469853904, left: 0.5731143358316058,
      right: 0.7375539699131937, flap: 0.3708748733806046}
    silhouette_iou: 0.5958050649815125
- step: 8682
  train_time_s: 5975.9
  eval:
    mean_surface_iou: 0.550265031608685
    per_class: {front: 0.5543537637932918, back: 0.5555763333084001, bottom: 0.5322838249758967, left: 0.5454545454545454,
      right: 0.7015568529329997, flap: 0.4123648691869763}
    silhouette_iou: 0.6425357037811693
- step: 9291
  train_time_s: 6575.2
  eval:
    mean_surface_iou: 0.5367911376915507
    per_class: {front: 0.6186283296222039, back: 0.5303367095537914, bottom: 0.5958130954118113, left: 0.5361181607822647,
      right: 0.5651811301670674, flap: 0.3746694006121661}
    silhouette_iou: 0.6541112405071596
- step: 9945
  train_time_s: 7175.3
  eval:
    mean_surface_iou: 0.5454274992370748
    per_class: {front: 0.657575401718435, back: 0.5858892482282753, bottom: 0.5190255947225857, left: 0.5185942002378653,
      right: 0.5501173581056322, flap: 0.4413631924096554}
    silhouette_iou: 0.6288971010869928
- step: 10257
  train_time_s: 7466.4
  eval:
    mean_surface_iou: 0.5764857464097769
    per_class: {front: 0.6697375932597098, back: 0.6288854351687388, bottom: 0.5175690311114403, left: 0.5462816925966728,
      right: 0.6511638755422867, flap: 0.4452768507798134}
    silhouette_iou: 0.6690602285606497
- step: 12310
  train_time_s: 8066.2
  eval:
    mean_surface_iou: 0.6282001495338281
    per_class: {front: 0.7180889216919446, back: 0.6309573655821286, bottom: 0.5417565403096637, left: 0.6373462506529896,
      right: 0.6910097331110974, flap: 0.5500420858551445}
    silhouette_iou: 0.7340105457659201
- step: 14356
  train_time_s: 8666.0
  eval:
    mean_surface_iou: 0.6164871992526751
    per_class: {front: 0.7496884735202493, back: 0.6439424516633032, bottom: 0.6501827455386733, left: 0.5781593473694495,
      right: 0.6475962541088612, flap: 0.4293539233155151}
    silhouette_iou: 0.7190545269914954
- step: 16185
  train_time_s: 9266.0
  eval:
    mean_surface_iou: 0.6970097575676243
    per_class: {front: 0.8155236345051814, back: 0.7082642760283261, bottom: 0.7526130987080244, left: 0.657544888664459,
      right: 0.654305101784368, flap: 0.593807545715387}
    silhouette_iou: 0.7743343667365734
- step: 18145
  train_time_s: 9861.5
  eval:
    mean_surface_iou: 0.7074778211036615
    per_class: {front: 0.6731651066206611, back: 0.7592375404363908, bottom: 0.8181756674469899, left: 0.7433138482230615,
      right: 0.6461998894374654, flap: 0.6047748744574006}
    silhouette_iou: 0.7815132996456734
- step: 20375
  train_time_s: 10761.0
  eval:
    mean_surface_iou: 0.6761932444073251
    per_class: {front: 0.8244520172430474, back: 0.6679939373699488, bottom: 0.620132906719173, left: 0.6270099557328574,
      right: 0.7336384969725063, flap: 0.5839321524064172}
    silhouette_iou: 0.7522437842179285
- step: 22670
  train_time_s: 11660.6
  eval:
    mean_surface_iou: 0.6617697255348762
    per_class: {front: 0.8255621248768252, back: 0.6687350835322196, bottom: 0.6000654905182368, left: 0.6863469694503748,
      right: 0.658795372955724, flap: 0.5311133118758768}
    silhouette_iou: 0.7467604847551688
- step: 24804
  train_time_s: 12560.4
  eval:
    mean_surface_iou: 0.6851334984960129
    per_class: {front: 0.8277784329070229, back: 0.6595488319164603, bottom: 0.7919546913021944, left: 0.6224082194724145,
      right: 0.681114919075259, flap: 0.5279958963027266}
    silhouette_iou: 0.7737492783648472
- step: 27025
  train_time_s: 13460.2
  eval:
    mean_surface_iou: 0.7413347184066632
    per_class: {front: 0.8613839160446715, back: 0.7359748972652198, bottom: 0.8492433437955628, left: 0.7123185744931682,
      right: 0.7132360593634869, flap: 0.5758515194778707}
    silhouette_iou: 0.8245645156259747
- step: 28506
  train_time_s: 14052.7
  eval:
    mean_surface_iou: 0.6899869626883682
    per_class: {front: 0.6770119375251985, back: 0.7237198572999651, bottom: 0.7879916836695162, left: 0.7309654992108295,
      right: 0.6398925337744166, flap: 0.5803402646502835}
    silhouette_iou: 0.7697940256659118
- step: 30171
  train_time_s: 14951.7
  eval:
    mean_surface_iou: 0.7124727557015665
    per_class: {front: 0.7054138100347342, back: 0.7375008063995871, bottom: 0.8556958463756902, left: 0.6888918701368393,
      right: 0.670436801857709, flap: 0.6168973994048389}
    silhouette_iou: 0.781549139510282
    trained_weights_surface_iou: 0.6876167197923766
- step: 31851
  train_time_s: 15850.9
  eval:
    mean_surface_iou: 0.7196889520509165
    per_class: {front: 0.7017980001834694, back: 0.7512736893114874, bottom: 0.8609517549813178, left: 0.7022201833108734,
      right: 0.6727960078632995, flap: 0.6290940766550522}
    silhouette_iou: 0.7893101548130552
    trained_weights_surface_iou: 0.6736583690940573
- step: 33362
  train_time_s: 16750.3
  eval:
    mean_surface_iou: 0.7226223628687739
    per_class: {front: 0.7065124726639238, back: 0.7381865470613994, bottom: 0.8686863003003426, left: 0.7065412872120609,
      right: 0.6956113833003231, flap: 0.6201961866745934}
    silhouette_iou: 0.7975195006047715
    trained_weights_surface_iou: 0.712418973438802
- step: 34803
  train_time_s: 17649.1
  eval:
    mean_surface_iou: 0.7538197013946614
    per_class: {front: 0.7527561671683803, back: 0.7501948815516535, bottom: 0.8611618508932161, left: 0.7760451259541618,
      right: 0.761478813347341, flap: 0.6212813694532159}
    silhouette_iou: 0.8462187912322979
    trained_weights_surface_iou: 0.6883355829988903
- step: 36584
  train_time_s: 18548.2
  eval:
    mean_surface_iou: 0.7429231428012812
    per_class: {front: 0.7025455413983482, back: 0.7451568144929054, bottom: 0.8171652777682674, left: 0.7925872595861656,
      right: 0.7835535074244752, flap: 0.6165304561375257}
    silhouette_iou: 0.8277563016212345
    trained_weights_surface_iou: 0.7442437407803401
- step: 37101
  train_time_s: 18825.9
  eval:
    mean_surface_iou: 0.7520325739128363
    per_class: {front: 0.7386188514659559, back: 0.7556888432904533, bottom: 0.8201870417580002, left: 0.7970817175425583,
      right: 0.7856608721484107, flap: 0.6149581172716394}
    silhouette_iou: 0.8379421390038704
    trained_weights_surface_iou: 0.7217655870512835
- step: 38731
  train_time_s: 19725.8
  eval:
    mean_surface_iou: 0.75937351275907
    per_class: {front: 0.7075220218604437, back: 0.7521263347553059, bottom: 0.835855019367108, left: 0.7791582314170294,
      right: 0.8002873862429455, flap: 0.6812920829115874}
    silhouette_iou: 0.8338364580517047
    trained_weights_surface_iou: 0.7326147339318626
- step: 39706
  train_time_s: 20625.1
  eval:
    mean_surface_iou: 0.7484974732838768
    per_class: {front: 0.7087672493100275, back: 0.753017801713846, bottom: 0.854137018272898, left: 0.7713775543945506,
      right: 0.7917918848302713, flap: 0.6118933311816678}
    silhouette_iou: 0.8322514142895627
    trained_weights_surface_iou: 0.7255389979720986
- step: 41062
  train_time_s: 21523.6
  eval:
    mean_surface_iou: 0.7403377075781017
    per_class: {front: 0.7142804126772062, back: 0.7493944797849406, bottom: 0.868112632632921, left: 0.7782702536036383,
      right: 0.7357492150100375, flap: 0.5962192517598671}
    silhouette_iou: 0.8273222848458222
    trained_weights_surface_iou: 0.7498083671452855
- step: 42754
  train_time_s: 22423.3
  eval:
    mean_surface_iou: 0.7660886696567846
    per_class: {front: 0.8611789876696132, back: 0.7535724091045771, bottom: 0.8281902462646239, left: 0.7742048065457436,
      right: 0.7346284694851263, flap: 0.644757098871023}
    silhouette_iou: 0.8435035582831624
    trained_weights_surface_iou: 0.7467285966705398
- step: 44321
  train_time_s: 23322.6
  eval:
    mean_surface_iou: 0.7696156755630988
    per_class: {front: 0.833706638772981, back: 0.7706235541113384, bottom: 0.861275204359673, left: 0.7864274617295189,
      right: 0.7511322132943754, flap: 0.6145289811107066}
    silhouette_iou: 0.8519640861836832
    trained_weights_surface_iou: 0.698382639909891
- step: 45571
  train_time_s: 24189.7
  eval:
    mean_surface_iou: 0.7776316860677331
    per_class: {front: 0.8508248187681945, back: 0.7870405151596458, bottom: 0.856554154410694, left: 0.8050637376419522,
      right: 0.7492265507786228, flap: 0.6170803396472894}
    silhouette_iou: 0.8569468260827622
    trained_weights_surface_iou: 0.7645207970606762
- step: 46539
  train_time_s: 25089.4
  eval:
    mean_surface_iou: 0.8166323491866309
    per_class: {front: 0.8702570103974434, back: 0.8200656262063641, bottom: 0.8768688954297178, left: 0.7642902445792207,
      right: 0.8516073816528483, flap: 0.7167049368541906}
    silhouette_iou: 0.876700942980664
    trained_weights_surface_iou: 0.7901419585570834
- step: 47516
  train_time_s: 25988.7
  eval:
    mean_surface_iou: 0.8215679724862537
    per_class: {front: 0.8879511993762327, back: 0.8325129214865863, bottom: 0.8710378182405307, left: 0.7725008964500578,
      right: 0.8472663478921301, flap: 0.7181386514719849}
    silhouette_iou: 0.8800242290484701
    trained_weights_surface_iou: 0.8166137759117409
- step: 48477
  train_time_s: 26887.7
  eval:
    mean_surface_iou: 0.825107845242585
    per_class: {front: 0.9033615398921332, back: 0.8284356446429544, bottom: 0.8815240159960156, left: 0.7841233523999005,
      right: 0.8303903444465693, flap: 0.7228121740779369}
    silhouette_iou: 0.8828139820481844
    trained_weights_surface_iou: 0.7946466847997163
- step: 49301
  train_time_s: 28283.7
  eval:
    mean_surface_iou: 0.8270839597827401
    per_class: {front: 0.8934298776950034, back: 0.8379855956594185, bottom: 0.8798401472865952, left: 0.7890962554008641,
      right: 0.8280216859785267, flap: 0.7341301966760322}
    silhouette_iou: 0.8837982431034103
    trained_weights_surface_iou: 0.8018737255984026
- step: 50180
  train_time_s: 29481.8
  eval:
    mean_surface_iou: 0.8281889207908756
    per_class: {front: 0.8972150311698263, back: 0.8357594370154104, bottom: 0.88207446613004, left: 0.7851636999364272,
      right: 0.8318094424268319, flap: 0.7371114480667172}
    silhouette_iou: 0.8853847634013758
    trained_weights_surface_iou: 0.8194934900664048
- step: 51218
  train_time_s: 30680.0
  eval:
    mean_surface_iou: 0.8165763798464075
    per_class: {front: 0.8208906656749722, back: 0.8337009384204398, bottom: 0.8852805096028658, left: 0.7709139875441845,
      right: 0.8376830935135658, flap: 0.7509890843224176}
    silhouette_iou: 0.8714390856785316
    trained_weights_surface_iou: 0.8263134461364534
- step: 53070
  train_time_s: 31836.0
  eval:
    mean_surface_iou: 0.8319906812161396
    per_class: {front: 0.8962616714297285, back: 0.8503445784471739, bottom: 0.8704546442702068, left: 0.7892525714736541,
      right: 0.8349034963244316, flap: 0.7507271253516425}
    silhouette_iou: 0.8838799420475856
    trained_weights_surface_iou: 0.7470139627456808
- step: 55217
  train_time_s: 33334.5
  eval:
    mean_surface_iou: 0.832293806185889
    per_class: {front: 0.9025157603252224, back: 0.8519396370368293, bottom: 0.8941477525589675, left: 0.7868096198298333,
      right: 0.8324309922199723, flap: 0.7259190751445087}
    silhouette_iou: 0.8828654831335512
    trained_weights_surface_iou: 0.7951207240248414
- step: 57233
  train_time_s: 34833.4
  eval:
    mean_surface_iou: 0.835359592655713
    per_class: {front: 0.9022558153161071, back: 0.8553890238934697, bottom: 0.889772046699742, left: 0.7519008436621185,
      right: 0.8698016085790885, flap: 0.7430382177837527}
    silhouette_iou: 0.882657063111918
    trained_weights_surface_iou: 0.8201799635900539
- step: 59258
  train_time_s: 36331.9
  eval:
    mean_surface_iou: 0.8494082202380874
    per_class: {front: 0.91232202496045, back: 0.8564889495526051, bottom: 0.8890166932106411, left: 0.7917382806745303,
      right: 0.9024681613584488, flap: 0.7444152116718489}
    silhouette_iou: 0.9030663481889581
    trained_weights_surface_iou: 0.8414631514093087
- step: 61379
  train_time_s: 37806.9
  eval:
    mean_surface_iou: 0.8468638366882271
    per_class: {front: 0.8959288990825688, back: 0.8602638316820661, bottom: 0.8809035812672177, left: 0.7975892052798559,
      right: 0.901639168285797, flap: 0.7448583345318568}
    silhouette_iou: 0.9058745113581093
    trained_weights_surface_iou: 0.8333124478505151
- step: 62834
  train_time_s: 39304.4
  eval:
    mean_surface_iou: 0.8332668121796721
    per_class: {front: 0.9187109018064245, back: 0.8542259414225941, bottom: 0.7973130300183894, left: 0.8026084379013931,
      right: 0.8724464535572058, flap: 0.7542961083720262}
    silhouette_iou: 0.8688627829048133
    trained_weights_surface_iou: 0.8298737971801128
- step: 64336
  train_time_s: 40802.2
  eval:
    mean_surface_iou: 0.8371795701394967
    per_class: {front: 0.9202325281577066, back: 0.8660129800803529, bottom: 0.7990590951919632, left: 0.7903404940816265,
      right: 0.9004115049477291, flap: 0.7470208183776023}
    silhouette_iou: 0.8726991501703756
    trained_weights_surface_iou: 0.8226816405405178
- step: 66361
  train_time_s: 42300.2
  eval:
    mean_surface_iou: 0.8447258766269757
    per_class: {front: 0.9221101992966002, back: 0.8599844427158573, bottom: 0.8640174911966749, left: 0.789285536964401,
      right: 0.8843480767383018, flap: 0.7486095128500192}
    silhouette_iou: 0.8905871622482794
    trained_weights_surface_iou: 0.8464553754603094
- step: 68535
  train_time_s: 43769.8
  eval:
    mean_surface_iou: 0.853326008572806
    per_class: {front: 0.9209831021970667, back: 0.8541615179723755, bottom: 0.8814834641922437, left: 0.8315627057678889,
      right: 0.8907162143413624, flap: 0.7410490469658989}
    silhouette_iou: 0.9061202343340181
    trained_weights_surface_iou: 0.8527277714688587
