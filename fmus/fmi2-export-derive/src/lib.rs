//! `#[derive(ModelVariables)]`: the one place an FMU declares its variables.
//!
//! Every field carrying `#[fmi(...)]` becomes an FMI 2.0 ScalarVariable; fields without it
//! are internal state (still part of the FMU state through serde). From this declaration the
//! derive generates the variable table (from which `modelDescription.xml` and the value
//! references come), the typed get/set dispatch and the constructor that applies the
//! declared start values. The doc comment of a field becomes its `description`.
//!
//! ```ignore
//! #[derive(ModelVariables, Clone, Serialize, Deserialize)]
//! struct Msd {
//!     /// Mass
//!     #[fmi(parameter, fixed, unit = "kg", start = 450.0, min = 0.0)]
//!     m: f64,
//!     /// Acceleration of the mass
//!     #[fmi(output, unit = "m/s2", depends_on = "x_base v_base")]
//!     a: f64,
//! }
//! ```
//!
//! `derivative_of = "x"` makes a Real variable the time derivative of the continuous state
//! `x`: a model whose variables declare derivatives exports Model Exchange as well
//! (`ModelStructure/Derivatives`, the `derivative` attribute), with its states and their
//! derivatives in the order of the derivative variables.

use fmi_standard::fmi2::{Causality, Initial, Variability};
use proc_macro::TokenStream;
use proc_macro2::TokenStream as Tokens;
use quote::{format_ident, quote};
use syn::{parse_macro_input, spanned::Spanned, Data, DeriveInput, Expr, Fields, LitStr, Type};

#[proc_macro_derive(ModelVariables, attributes(fmi))]
pub fn derive_model_variables(input: TokenStream) -> TokenStream {
    let input = parse_macro_input!(input as DeriveInput);
    match expand(&input) {
        Ok(t) => t.into(),
        Err(e) => e.to_compile_error().into(),
    }
}

#[derive(Clone, Copy, PartialEq)]
enum Kind {
    Real,
    Integer,
    Boolean,
    Str,
    Enumeration,
}

struct Var {
    field: syn::Ident,
    ty: Type,
    kind: Kind,
    name: String,
    description: String,
    causality: Option<Causality>,
    variability: Option<Variability>,
    initial: Option<Initial>,
    unit: Option<String>,
    display_unit: Option<String>,
    min: Option<Expr>,
    max: Option<Expr>,
    nominal: Option<Expr>,
    start: Option<Expr>,
    depends_on: Option<(Vec<String>, proc_macro2::Span)>,
    /// This variable is the time derivative of the continuous state named here (Model
    /// Exchange: `derivative="..."` in the modelDescription).
    derivative_of: Option<(String, proc_macro2::Span)>,
}

/// The causality a key of `#[fmi(...)]` names: its modelDescription spelling in snake_case
/// (`parameter`, `calculated_parameter`, ...).
fn causality_key(key: &str) -> Option<Causality> {
    Causality::spellings()
        .iter()
        .find(|s| snake_case(s) == key)
        .and_then(|s| s.parse().ok())
}

/// The Rust identifier of an attribute's variant (its Debug name), for the generated code.
fn variant(value: impl std::fmt::Debug) -> proc_macro2::Ident {
    format_ident!("{}", format!("{value:?}"))
}

fn snake_case(camel: &str) -> String {
    let mut out = String::with_capacity(camel.len() + 4);
    for c in camel.chars() {
        if c.is_ascii_uppercase() {
            out.push('_');
            out.push(c.to_ascii_lowercase());
        } else {
            out.push(c);
        }
    }
    out
}

fn kind_of(ty: &Type) -> Kind {
    if let Type::Path(p) = ty {
        if let Some(id) = p.path.get_ident() {
            return match id.to_string().as_str() {
                "f64" => Kind::Real,
                "i32" => Kind::Integer,
                "bool" => Kind::Boolean,
                "String" => Kind::Str,
                _ => Kind::Enumeration,
            };
        }
    }
    Kind::Enumeration
}

fn doc_of(attrs: &[syn::Attribute]) -> String {
    let mut lines = Vec::new();
    for a in attrs {
        if !a.path().is_ident("doc") {
            continue;
        }
        if let syn::Meta::NameValue(nv) = &a.meta {
            if let Expr::Lit(syn::ExprLit {
                lit: syn::Lit::Str(s),
                ..
            }) = &nv.value
            {
                lines.push(s.value().trim().to_string());
            }
        }
    }
    lines.join(" ").trim().to_string()
}

fn parse_var(field: &syn::Field) -> syn::Result<Option<Var>> {
    let Some(attr) = field.attrs.iter().find(|a| a.path().is_ident("fmi")) else {
        return Ok(None);
    };
    let ident = field.ident.clone().expect("named field");
    let mut v = Var {
        name: ident.to_string(),
        field: ident,
        ty: field.ty.clone(),
        kind: kind_of(&field.ty),
        description: doc_of(&field.attrs),
        causality: None,
        variability: None,
        initial: None,
        unit: None,
        display_unit: None,
        min: None,
        max: None,
        nominal: None,
        start: None,
        depends_on: None,
        derivative_of: None,
    };
    attr.parse_nested_meta(|meta| {
        let key = meta
            .path
            .get_ident()
            .map(|i| i.to_string())
            .unwrap_or_default();
        if let Some(c) = causality_key(&key) {
            if v.causality.is_some() {
                return Err(meta.error("causality given twice"));
            }
            v.causality = Some(c);
            return Ok(());
        }
        if let Ok(x) = key.parse::<Variability>() {
            if v.variability.is_some() {
                return Err(meta.error("variability given twice"));
            }
            v.variability = Some(x);
            return Ok(());
        }
        let string = |meta: &syn::meta::ParseNestedMeta| -> syn::Result<String> {
            Ok(meta.value()?.parse::<LitStr>()?.value())
        };
        match key.as_str() {
            "name" => v.name = string(&meta)?,
            "description" => v.description = string(&meta)?,
            "unit" => v.unit = Some(string(&meta)?),
            "display_unit" => v.display_unit = Some(string(&meta)?),
            "initial" => {
                let Ok(initial) = string(&meta)?.parse::<Initial>() else {
                    return Err(meta.error("initial must be exact, approx or calculated"));
                };
                v.initial = Some(initial);
            }
            "min" => v.min = Some(meta.value()?.parse()?),
            "max" => v.max = Some(meta.value()?.parse()?),
            "nominal" => v.nominal = Some(meta.value()?.parse()?),
            "start" => v.start = Some(meta.value()?.parse()?),
            "depends_on" => {
                let s: LitStr = meta.value()?.parse()?;
                let names = s
                    .value()
                    .split(|c: char| c == ',' || c.is_whitespace())
                    .filter(|n| !n.is_empty())
                    .map(str::to_string)
                    .collect();
                v.depends_on = Some((names, s.span()));
            }
            "derivative_of" => {
                let s: LitStr = meta.value()?.parse()?;
                v.derivative_of = Some((s.value(), s.span()));
            }
            _ => return Err(meta.error(format!("unknown fmi attribute `{key}`"))),
        }
        Ok(())
    })?;
    if v.causality.is_none() {
        return Err(syn::Error::new(
            attr.span(),
            "give a causality: parameter, calculated_parameter, input, output, local or independent",
        ));
    }
    Ok(Some(v))
}

fn opt_str(s: &Option<String>) -> Tokens {
    match s {
        Some(s) => quote!(::core::option::Option::Some(#s)),
        None => quote!(::core::option::Option::None),
    }
}

fn opt_f64(e: &Option<Expr>) -> Tokens {
    match e {
        Some(e) => quote!(::core::option::Option::Some((#e) as f64)),
        None => quote!(::core::option::Option::None),
    }
}

fn expand(input: &DeriveInput) -> syn::Result<Tokens> {
    let Data::Struct(data) = &input.data else {
        return Err(syn::Error::new(
            input.span(),
            "ModelVariables needs a struct",
        ));
    };
    let Fields::Named(fields) = &data.fields else {
        return Err(syn::Error::new(
            input.span(),
            "ModelVariables needs named fields",
        ));
    };
    let mut vars = Vec::new();
    let mut internal = Vec::new();
    for f in &fields.named {
        match parse_var(f)? {
            Some(v) => vars.push(v),
            None => internal.push(f.ident.clone().expect("named field")),
        }
    }
    // Names are the public interface: catch duplicates and dangling dependencies at compile time.
    for (i, v) in vars.iter().enumerate() {
        if vars[..i].iter().any(|w| w.name == v.name) {
            return Err(syn::Error::new(
                v.field.span(),
                format!("variable name `{}` declared twice", v.name),
            ));
        }
        if let Some((deps, span)) = &v.depends_on {
            for d in deps {
                if !vars.iter().any(|w| &w.name == d) {
                    return Err(syn::Error::new(
                        *span,
                        format!("depends_on names `{d}`, which is not a variable"),
                    ));
                }
            }
        }
        if let Some((state, span)) = &v.derivative_of {
            let Some(w) = vars.iter().find(|w| &w.name == state) else {
                return Err(syn::Error::new(
                    *span,
                    format!("derivative_of names `{state}`, which is not a variable"),
                ));
            };
            if v.kind != Kind::Real || w.kind != Kind::Real {
                return Err(syn::Error::new(
                    *span,
                    "a state and its derivative must both be Real (f64) variables",
                ));
            }
            if vars[..i]
                .iter()
                .any(|u| u.derivative_of.as_ref().is_some_and(|d| &d.0 == state))
            {
                return Err(syn::Error::new(
                    *span,
                    format!("state `{state}` has two derivatives"),
                ));
            }
        }
    }

    let krate = quote!(::fmi2_export);
    let ident = &input.ident;
    let (impl_g, ty_g, where_g) = input.generics.split_for_impl();

    let infos = vars.iter().map(|v| {
        let name = &v.name;
        let description = &v.description;
        // The variants' Debug names are their Rust identifiers.
        let causality = variant(v.causality.unwrap());
        let variability = match &v.variability {
            Some(x) => {
                let x = variant(x);
                quote!(::core::option::Option::Some(#krate::Variability::#x))
            }
            None => quote!(::core::option::Option::None),
        };
        let initial = match &v.initial {
            Some(x) => {
                let x = variant(x);
                quote!(::core::option::Option::Some(#krate::Initial::#x))
            }
            None => quote!(::core::option::Option::None),
        };
        let ty = &v.ty;
        let vtype = match v.kind {
            Kind::Real => quote!(#krate::VarType::Real),
            Kind::Integer => quote!(#krate::VarType::Integer),
            Kind::Boolean => quote!(#krate::VarType::Boolean),
            Kind::Str => quote!(#krate::VarType::String),
            Kind::Enumeration => {
                quote!(#krate::VarType::Enumeration(<#ty as #krate::Enumeration>::TYPE))
            }
        };
        let start = match (&v.start, v.kind) {
            (None, _) => quote!(::core::option::Option::None),
            (Some(e), Kind::Real) => {
                quote!(::core::option::Option::Some(#krate::StartValue::Real((#e) as f64)))
            }
            (Some(e), Kind::Integer) => {
                quote!(::core::option::Option::Some(#krate::StartValue::Integer(#e)))
            }
            (Some(e), Kind::Boolean) => {
                quote!(::core::option::Option::Some(#krate::StartValue::Boolean(#e)))
            }
            (Some(e), Kind::Str) => {
                quote!(::core::option::Option::Some(#krate::StartValue::String(#e)))
            }
            (Some(e), Kind::Enumeration) => quote!(::core::option::Option::Some(
                #krate::StartValue::Integer((#e) as i32)
            )),
        };
        let unit = opt_str(&v.unit);
        let display_unit = opt_str(&v.display_unit);
        let (min, max, nominal) = (opt_f64(&v.min), opt_f64(&v.max), opt_f64(&v.nominal));
        let deps = match &v.depends_on {
            Some((d, _)) => quote!(::core::option::Option::Some(&[#(#d),*])),
            None => quote!(::core::option::Option::None),
        };
        let derivative_of = match &v.derivative_of {
            Some((d, _)) => quote!(::core::option::Option::Some(#d)),
            None => quote!(::core::option::Option::None),
        };
        quote! {
            #krate::VariableInfo {
                name: #name,
                description: #description,
                causality: #krate::Causality::#causality,
                variability: #variability,
                initial: #initial,
                ty: #vtype,
                unit: #unit,
                display_unit: #display_unit,
                min: #min,
                max: #max,
                nominal: #nominal,
                start: #start,
                depends_on: #deps,
                derivative_of: #derivative_of,
            }
        }
    });
    let n = vars.len();

    let arms = |kinds: &[Kind], make: &dyn Fn(usize, &Var) -> Tokens| -> Vec<Tokens> {
        vars.iter()
            .enumerate()
            .filter(|(_, v)| kinds.contains(&v.kind))
            .map(|(i, v)| make(i, v))
            .collect()
    };
    let get_real = arms(&[Kind::Real], &|i, v| {
        let f = &v.field;
        quote!(#i => ::core::option::Option::Some(self.#f),)
    });
    let set_real = arms(&[Kind::Real], &|i, v| {
        let f = &v.field;
        quote!(#i => { self.#f = value; true })
    });
    let get_integer = arms(&[Kind::Integer, Kind::Enumeration], &|i, v| {
        let f = &v.field;
        if v.kind == Kind::Integer {
            quote!(#i => ::core::option::Option::Some(self.#f),)
        } else {
            quote!(#i => ::core::option::Option::Some(#krate::Enumeration::to_i32(self.#f)),)
        }
    });
    let set_integer = arms(&[Kind::Integer, Kind::Enumeration], &|i, v| {
        let f = &v.field;
        let ty = &v.ty;
        if v.kind == Kind::Integer {
            quote!(#i => { self.#f = value; true })
        } else {
            quote!(#i => match <#ty as #krate::Enumeration>::from_i32(value) {
                ::core::option::Option::Some(e) => { self.#f = e; true }
                ::core::option::Option::None => false,
            })
        }
    });
    let get_boolean = arms(&[Kind::Boolean], &|i, v| {
        let f = &v.field;
        quote!(#i => ::core::option::Option::Some(self.#f),)
    });
    let set_boolean = arms(&[Kind::Boolean], &|i, v| {
        let f = &v.field;
        quote!(#i => { self.#f = value; true })
    });
    let get_string = arms(&[Kind::Str], &|i, v| {
        let f = &v.field;
        quote!(#i => ::core::option::Option::Some(self.#f.as_str()),)
    });
    let set_string = arms(&[Kind::Str], &|i, v| {
        let f = &v.field;
        quote!(#i => { self.#f = ::std::string::String::from(value); true })
    });
    let init_fields = vars.iter().map(|v| {
        let f = &v.field;
        match (&v.start, v.kind) {
            (Some(e), Kind::Real) => quote!(#f: (#e) as f64,),
            (Some(e), Kind::Str) => quote!(#f: ::std::string::String::from(#e),),
            (Some(e), _) => quote!(#f: #e,),
            (None, _) => quote!(#f: ::core::default::Default::default(),),
        }
    });
    let init_internal = internal
        .iter()
        .map(|f| quote!(#f: ::core::default::Default::default(),));

    Ok(quote! {
        impl #impl_g #krate::ModelVariables for #ident #ty_g #where_g {
            fn variables() -> &'static [#krate::VariableInfo] {
                static VARIABLES: [#krate::VariableInfo; #n] = [#(#infos),*];
                &VARIABLES
            }
            fn from_start_values() -> Self {
                Self { #(#init_fields)* #(#init_internal)* }
            }
            #[inline]
            fn get_real(&self, index: usize) -> ::core::option::Option<f64> {
                match index { #(#get_real)* _ => ::core::option::Option::None }
            }
            #[inline]
            fn set_real(&mut self, index: usize, value: f64) -> bool {
                #[allow(unreachable_code)]
                match index { #(#set_real)* _ => false }
            }
            fn get_integer(&self, index: usize) -> ::core::option::Option<i32> {
                match index { #(#get_integer)* _ => ::core::option::Option::None }
            }
            fn set_integer(&mut self, index: usize, value: i32) -> bool {
                match index { #(#set_integer)* _ => { let _ = value; false } }
            }
            fn get_boolean(&self, index: usize) -> ::core::option::Option<bool> {
                match index { #(#get_boolean)* _ => ::core::option::Option::None }
            }
            fn set_boolean(&mut self, index: usize, value: bool) -> bool {
                match index { #(#set_boolean)* _ => { let _ = value; false } }
            }
            fn get_string(&self, index: usize) -> ::core::option::Option<&str> {
                match index { #(#get_string)* _ => ::core::option::Option::None }
            }
            fn set_string(&mut self, index: usize, value: &str) -> bool {
                match index { #(#set_string)* _ => { let _ = value; false } }
            }
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn attribute_keys_are_the_spellings_in_snake_case() {
        let keys = [
            ("parameter", Causality::Parameter),
            ("calculated_parameter", Causality::CalculatedParameter),
            ("input", Causality::Input),
            ("output", Causality::Output),
            ("local", Causality::Local),
            ("independent", Causality::Independent),
        ];
        for (key, c) in keys {
            assert_eq!(causality_key(key), Some(c));
            assert_eq!(variant(c).to_string(), format!("{c:?}"));
        }
        assert_eq!(causality_key("calculatedParameter"), None);
        assert_eq!(causality_key("fixed"), None);
        assert_eq!("tunable".parse::<Variability>(), Ok(Variability::Tunable));
    }
}
