# test/mindlin.py of YADE's examples with demcontact's functors, headless (no
# qt, no plot): the material's Poisson's ratio 0.6 is outside the range of
# every elastic law. The Ip2 meets it inside the interaction loop, the run
# stops after that step and O.run raises ValueError: the script ends with
# YADE's traceback and a non-zero exit (run by tests/yade_loop.rs).
O.engines = [
        ForceResetter(),
        InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Box_Aabb()]),
        InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Box_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_DemContactPhys()],
                        [Law2_ScGeom_DemContactPhys_DemContact()]),
        NewtonIntegrator(damping=0.0, gravity=(10, 0, 0)),
]
mat = FrictMat(young=600.0e6, poisson=0.6, density=2.60e3, frictionAngle=radians(26), label='Friction')
O.materials.append(mat)
s0 = sphere([0, 0, 0], 1, color=[0, 1, 0], fixed=False, wire=True, material='Friction')
s1 = sphere([2, 0, 0], 1, color=[0, 2, 0], fixed=True, wire=True, material='Friction')
O.bodies.append(s0)
O.bodies.append(s1)
O.dt = .2 * PWaveTimeStep()
O.run(100, True)
print('mindlin.py: the run was not stopped, iter', O.iter)
