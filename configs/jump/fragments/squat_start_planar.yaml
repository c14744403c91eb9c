# Static start state of planar_10dof_18mus.yaml, written by
#   dynopt model equilibrium ../../models/planar_10dof_18mus.yaml --q pelvis_ty=0.709 --q pelvis_tilt=-0.435 --q hip_flexion_r=1.3265 --q hip_flexion_l=1.3265 --q knee_angle_r=-1.3963 --q knee_angle_l=-1.3963 --q ankle_angle_r=0.5 --q ankle_angle_l=0.5 --q lumbar_extension=-0.1745 --start-activation 0.05 --reserve lumbar_extension --free pelvis_t? --free ankle* -o squat_start_planar.yaml
# converged in 21 iterations: vertical ground force 737.11292459 N (body weight 737.11292459 N), centre of mass height 0.791431021406 m, largest activation 0.427753380979, max |M0 qdd| 7.85238368957e-11 N m or N, max |dF~T/dt| 5.0282834961e-05 1/s.
# Pose held exactly: pelvis_tilt hip_flexion_r knee_angle_r hip_flexion_l knee_angle_l lumbar_extension; free: pelvis_tx pelvis_ty ankle_angle_r ankle_angle_l
# Largest pose change from the requested pose: 0 (pelvis_tilt).
# centre of mass (x, y, z) = (0.0636125312189, 0.791431021406, 2.16942559053e-18) m; contact spheres (x, clearance, z) in m: r_heel_lat (-0.0263346302474, -0.000743227088755, 0.11642) r_heel_med (-0.0263346302474, -0.000743227088755, 0.05642) r_toe_lat (0.116165289586, -0.000592072891166, 0.13242) r_toe_med (0.158665265676, -0.000546991814693, 0.06392) r_toe (0.223465229221, -0.00047825643221, 0.1065) l_heel_lat (-0.0263346302474, -0.000743227088759, -0.11642) l_heel_med (-0.0263346302474, -0.000743227088759, -0.05642) l_toe_lat (0.116165289586, -0.000592072891157, -0.13242) l_toe_med (0.158665265676, -0.000546991814679, -0.06392) l_toe (0.223465229221, -0.000478256432191, -0.1065)
# reserve tau/lumbar_extension: 53.2452778542534 N m or N
initial:
  q/pelvis_tilt: -0.435
  q/pelvis_tx: 6.818802758820593e-10
  q/pelvis_ty: 0.7127688020881456
  q/hip_flexion_r: 1.3265
  q/knee_angle_r: -1.3963
  q/ankle_angle_r: 0.5058607314100612
  q/hip_flexion_l: 1.3265
  q/knee_angle_l: -1.3963
  q/ankle_angle_l: 0.5058607314101576
  q/lumbar_extension: -0.1745
  v/pelvis_tilt: 0
  v/pelvis_tx: 0
  v/pelvis_ty: 0
  v/hip_flexion_r: 0
  v/knee_angle_r: 0
  v/ankle_angle_r: 0
  v/hip_flexion_l: 0
  v/knee_angle_l: 0
  v/ankle_angle_l: 0
  v/lumbar_extension: 0
  a/hamstrings_r: 0.2018504301467463
  a/bifemsh_r: 0.01
  a/glut_max_r: 0.1414644775261139
  a/iliopsoas_r: 0.01
  a/rect_fem_r: 0.01
  a/vasti_r: 0.42775338097918064
  a/gastroc_r: 0.01
  a/soleus_r: 0.01
  a/tib_ant_r: 0.16419333656674953
  a/hamstrings_l: 0.20185043014234086
  a/bifemsh_l: 0.01
  a/glut_max_l: 0.14146447749812516
  a/iliopsoas_l: 0.01
  a/rect_fem_l: 0.01
  a/vasti_l: 0.42775338097860993
  a/gastroc_l: 0.01
  a/soleus_l: 0.01
  a/tib_ant_l: 0.1641933366111416
  ft/hamstrings_r: 0.2107940419537321
  ft/bifemsh_r: -0.005763107704934008
  ft/glut_max_r: 0.12847978859332002
  ft/iliopsoas_r: -0.016905489895923626
  ft/rect_fem_r: -0.003443704955245888
  ft/vasti_r: 0.4137395769088707
  ft/gastroc_r: 0.00410023969572876
  ft/soleus_r: 0.08743504877413892
  ft/tib_ant_r: 0.01669439069685474
  ft/hamstrings_l: 0.21079404194977275
  ft/bifemsh_l: -0.005763107704934008
  ft/glut_max_l: 0.12847978856679151
  ft/iliopsoas_l: -0.016905489895923626
  ft/rect_fem_l: -0.003443704955245888
  ft/vasti_l: 0.41373957690834495
  ft/gastroc_l: 0.004100239695733688
  ft/soleus_l: 0.0874350487741706
  ft/tib_ant_l: 0.016694390704816393
