//! Rust structs shown field by field: the methods of the frozen classes over them, and dicts.

/// `#[pymethods] impl $class` for a frozen class over a Rust struct held in `self.inner`: a
/// read-only property per listed `f64` field (its doc comment the property's docstring), an
/// inherent `fields()` giving `[(name, value)]` of them in order, a `__repr__` of the form
/// `$name(field=value, ...)` over them, and then the further methods given, as written.
///
/// A macro because PyO3 takes a class's methods from its one `#[pymethods]` block, which
/// cannot itself contain macro calls.
macro_rules! field_view {
    (
        $class:ident as $name:literal {
            $($(#[doc = $doc:literal])* $field:ident,)+
        }
        $($more:tt)*
    ) => {
        impl $class {
            /// The listed fields with their names, in order.
            fn fields(&self) -> Vec<(&'static str, f64)> {
                vec![$((stringify!($field), self.inner.$field)),+]
            }
        }

        #[pyo3::pymethods]
        impl $class {
            $(
                $(#[doc = $doc])*
                #[getter]
                fn $field(&self) -> f64 {
                    self.inner.$field
                }
            )+

            fn __repr__(&self) -> String {
                crate::command::fields_repr($name, &self.fields())
            }

            $($more)*
        }
    };
}

pub(crate) use field_view;

/// A new `PyDict` of fields of the struct `$of`, each under its own name (`field`), or of
/// values computed from it (`name = value`), in the order given; `?` on the way, so the
/// caller returns a `PyResult`. A macro because a function cannot name fields.
macro_rules! fields_dict {
    ($py:expr, $of:expr => { $($key:ident $(= $value:expr)?),+ $(,)? }) => {{
        let of = $of;
        let d = pyo3::types::PyDict::new($py);
        $(
            let value = $crate::view::fields_dict!(@value of, $key $(, $value)?);
            d.set_item(stringify!($key), value)?;
        )+
        Ok::<_, pyo3::PyErr>(d)
    }};
    (@value $of:ident, $key:ident) => {
        $of.$key
    };
    (@value $of:ident, $key:ident, $value:expr) => {
        $value
    };
}

pub(crate) use fields_dict;
