//! Materials and building blocks shared by the outdoor recipes.

use nalgebra::Point3;

use crate::composite::{Facade, FacadeMaterials};
use crate::scene::{Material, MaterialId, SceneBuilder};
use crate::shape::Shape;

/// Mean free path of a laser ray in a tree crown (metres): leaves and twigs let about half of
/// the rays 0.5 m deep.
pub const CROWN_MEAN_FREE_PATH_M: f64 = 0.7;
/// Mean free path in a hedge or bush (denser than a crown).
pub const HEDGE_MEAN_FREE_PATH_M: f64 = 0.25;
/// Mean free path in a spoked wheel seen face-on.
pub const SPOKES_MEAN_FREE_PATH_M: f64 = 0.05;

/// The outdoor palette.
pub struct Outdoor {
    pub ground: MaterialId,
    pub plaster: MaterialId,
    pub brick: MaterialId,
    pub glass: MaterialId,
    pub door: MaterialId,
    pub stone: MaterialId,
    pub bronze: MaterialId,
    pub pole: MaterialId,
    pub lantern: MaterialId,
    pub wood: MaterialId,
    pub bark: MaterialId,
    pub leaves: MaterialId,
    pub hedge: MaterialId,
    pub spokes: MaterialId,
    pub clothes: MaterialId,
    pub skin: MaterialId,
    pub car_paint: MaterialId,
    pub cable: MaterialId,
    pub sign: MaterialId,
}

/// Register the outdoor materials.
pub fn outdoor_materials(b: &mut SceneBuilder) -> Outdoor {
    Outdoor {
        ground: b.material(Material::new("paving", 0.3, [105, 100, 98], 17.0, 3.0)),
        plaster: b.material(Material::new("plaster", 0.65, [214, 202, 180], 12.0, 2.0)),
        brick: b.material(Material::new("brick", 0.45, [160, 78, 56], 13.0, 2.0)),
        glass: b.material(Material::new("glass", 0.08, [70, 90, 110], 8.0, 1.0)),
        door: b.material(Material::new("wood door", 0.35, [105, 64, 34], 11.0, 1.0)),
        stone: b.material(Material::new("sandstone", 0.55, [190, 180, 160], 14.0, 1.5)),
        bronze: b.material(Material::new("bronze", 0.3, [120, 95, 45], 16.0, 2.0)),
        pole: b.material(Material::new("painted steel", 0.4, [55, 60, 58], 15.0, 1.0)),
        lantern: b.material(Material::new("lantern", 0.7, [240, 238, 220], 24.0, 1.0)),
        wood: b.material(Material::new("bench wood", 0.4, [140, 100, 62], 16.0, 1.0)),
        bark: b.material(Material::new("bark", 0.3, [84, 62, 44], 12.0, 1.0)),
        leaves: b.material(
            Material::new("leaves", 0.5, [62, 118, 50], 10.0, 1.5)
                .volumetric(CROWN_MEAN_FREE_PATH_M),
        ),
        hedge: b.material(
            Material::new("hedge", 0.45, [50, 100, 42], 11.0, 1.0)
                .volumetric(HEDGE_MEAN_FREE_PATH_M),
        ),
        spokes: b.material(
            Material::new("spokes", 0.4, [90, 90, 90], 14.0, 0.5)
                .volumetric(SPOKES_MEAN_FREE_PATH_M),
        ),
        clothes: b.material(Material::new("clothes", 0.35, [60, 60, 90], 25.0, 2.0)),
        skin: b.material(Material::new("skin", 0.45, [220, 180, 150], 33.0, 0.5)),
        car_paint: b.material(Material::new("car paint", 0.5, [150, 30, 30], 16.0, 2.0)),
        cable: b.material(Material::new("cable", 0.15, [30, 30, 30], 12.0, 0.5)),
        sign: b.material(Material::new("sign", 0.8, [230, 230, 240], 15.0, 1.0)),
    }
}

/// A building of `width` at `origin` with direction `yaw`: `floors` storeys, doors at slots,
/// window sills and a drainpipe at each end.
pub fn building(
    origin: (f64, f64),
    yaw: f64,
    width: f64,
    floors: usize,
    wall: MaterialId,
    m: &Outdoor,
    doors: &[usize],
) -> Vec<(Shape, MaterialId)> {
    let facade = Facade::regular(
        Point3::new(origin.0, origin.1, 0.0),
        yaw,
        width,
        floors,
        3.4,
        3.2,
        (1.3, 1.7, 0.9),
        (1.4, 2.5),
        doors,
    );
    let mut parts = facade.parts(FacadeMaterials {
        wall,
        glass: m.glass,
        door: m.door,
    });
    parts.extend(facade.sills(m.stone));
    let (along, out) = (
        nalgebra::Vector3::new(yaw.cos(), yaw.sin(), 0.0),
        facade.outward_normal(),
    );
    for x in [0.25, width - 0.25] {
        let foot = facade.origin + along * x + out * 0.08;
        parts.extend(crate::composite::pipe(
            foot,
            foot + nalgebra::Vector3::new(0.0, 0.0, facade.height),
            0.05,
            m.pole,
        ));
    }
    parts
}
